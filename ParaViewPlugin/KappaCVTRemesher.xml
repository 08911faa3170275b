<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="KappaCVTRemesher" class="vtkKappaCVTRemesher" label="KappaCVT Remesh">
      <Documentation short_help="Remesh into N vertices, homeomorphic even with few samples (kappa-CVT)."
                     long_help="The whole kappa-CVT pipeline: local feature size, curvature, curvature-dominant segmentation, restricted CVT of each segment with density sqrt(kappa), stitching, and the Table 1 metrics against the input. The paper's baselines (uniform and lfs CVT) are the other methods.">
        kappa-CVT cuts the surface where flat sheets pass close to each other, remeshes
        each piece with seeds allocated by curvature, and stitches the pieces into one
        oriented manifold; Uniform CVT and LFS CVT remesh the whole surface at once
        (density 1 and 1/lfs^2) and are the paper's baselines. The output carries
        SegmentId, StitchFace, Quality, MinAngle and NonManifold cell arrays (colour by
        SegmentId to see the pieces, by NonManifold to see errors) and field data with
        the metrics (errors, Homeomorphic, H_mean, Q_min, ...) and the time of each stage.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A manifold triangle surface.</Documentation>
      </InputProperty>
      <InputProperty name="Features" port_index="1" command="SetInputConnection" panel_visibility="advanced">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>Optional: creases to keep besides the detected ones (FeatureAngle), as the line cells of a polydata whose points are vertices of the input, such as the Feature Edges filter applied to it. Each segment is followed along the input's edges; a point farther than 1e-6 of the diagonal from every vertex is an error.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Method" command="SetMethod" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="KappaCVT"/>
          <Entry value="1" text="Uniform CVT"/>
          <Entry value="2" text="LFS CVT"/>
        </EnumerationDomain>
        <Documentation>kappa-CVT, or one of the paper's baselines.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfSamples" command="SetNumberOfSamples" number_of_elements="1" default_values="2000">
        <IntRangeDomain name="range" min="4" max="10000000"/>
        <Documentation>Number of output vertices (seeds).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ProjectToSurface" command="SetProjectToSurface" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Move the output vertices onto the input surface.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PreserveBoundary" command="SetPreserveBoundary" number_of_elements="1"
                         default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Keep the input's border loops: the seeds of the cells along a border loop lie on it, spaced by a 1D CVT of the density along it, so the output's border vertices are on the input's border and its border edges follow it; a hole smaller than the spacing keeps its loop. PaperMode turns it off (the paper's CVT lets border cells keep their seeds inside).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FeatureAngle" command="SetFeatureAngle" number_of_elements="1"
                            default_values="40" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>Keep the input's sharp creases (κCVT with the dual assembly): the edges whose two faces' normals differ by more than this angle (degrees) are chained into lines; the cells that meet a line get their seeds on it (a 1D CVT of the density along it) and every corner (lines meeting, ending, or turning by more than the angle) holds a fixed seed, so the output has a vertex on every corner and edges along the lines. Corners closer together than half the local spacing, and lines closer than 0.3 of it, keep one of them; lines shorter than two spacings (noise on scans) are not kept. 0 turns it off (the paper's behaviour: creases are rounded off); PaperMode turns it off.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FitToSurface" command="SetFitToSurface" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Then offset the vertices along their normals so that the triangles straddle the input surface instead of cutting chords under it (least squares; about half the distance to the surface on smooth parts). Border vertices stay; the connectivity never changes. For κCVT it runs once, after the stitching.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PaperMode" command="SetPaperMode" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Reproduce the paper as published: a fixed seed count (no piece-topology steps, no repair), sweep merging, no radius cap, no sub-cell segment absorption, greedy zipping, no stitch relaxation, flips or collapses, no surface fit. Overrides Enforce Piece Topology, Repair Topology, Cap Radius, Stitch Relax Iterations and Fit To Surface.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" value="0"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="StitchRelaxIterations" command="SetStitchRelaxIterations" number_of_elements="1"
                         default_values="3" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>Relaxation sweeps over the stitches, then needle collapses and edge flips that raise the worst quality, then the sweeps again (0: the paper's stitches, untouched).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" value="0"/>
        </Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="RadiusFactor" command="SetRadiusFactor" number_of_elements="1"
                            default_values="1.1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="100"/>
        <Documentation>Segmentation: alpha, the ball radius is 2 alpha lfs.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="CapRadius" command="SetCapRadius" number_of_elements="1"
                         default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Segmentation: cap the ball radius by twice the predicted seed spacing (off: the paper, slower).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" value="0"/>
        </Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="SourceSpacing" command="SetSourceSpacing" number_of_elements="1"
                            default_values="0.125" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Segmentation: faces are grouped into clusters of radius Source Spacing times the ball radius, and only one face per cluster is tested (0: every face, the paper; slower on fine inputs).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="SeedAllocation" command="SetSeedAllocation" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="By Density"/>
          <Entry value="1" text="By Sqrt Density"/>
        </EnumerationDomain>
        <Documentation>Seeds per segment proportional to the integral of rho (the paper) or of sqrt(rho).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" value="0"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="RepairTopology" command="SetRepairTopology" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>KappaCVT: insert seeds in every piece where a restricted Voronoi cell is not a disk, and re-optimise (adds a few vertices).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" value="0"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="PieceAssembly" command="SetPieceAssembly" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Dual"/>
          <Entry value="1" text="Stitch"/>
        </EnumerationDomain>
        <Documentation>KappaCVT: how the remeshed segments become one surface. Dual: the dual of the segment-restricted Voronoi partition, refined by inserting seeds until the partition has the closed-ball property, which makes the result homeomorphic to the input (DualCertified 1 in field data). Stitch: the paper's, each segment's restricted Delaunay triangulation stitched to its neighbours.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" value="0"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="EnforcePieceTopology" command="SetEnforcePieceTopology" number_of_elements="1"
                         default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>KappaCVT: make each segment's remesh keep the segment's topology (Dual: the closed-ball refinement; Stitch: refine around short boundary loops, retry pinched segments with more seeds). Adds vertices where the segments need them; off: the paper's fixed seed count.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" value="0"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="AddSurfaceSamples" command="SetAddSurfaceSamples" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>KappaCVT and LFS CVT: add samples on triangles longer than the lfs estimated at each of their corners before estimating lfs again (a part sampled coarser than its thickness would get too large an lfs). A coarse input (fewer vertices than Number Of Samples), refined first, is densified whatever this says. Uniform CVT does not use lfs.</Documentation>
        <Hints>
          <!-- lfs is computed for KappaCVT (0) and LFS CVT (2) only. -->
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" values="0 2"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="RepairInput" command="SetRepairInput" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Repair the input first with CGAL Polygon Mesh Processing: remove degenerate faces, cut non-manifold edges and vertices apart, stitch coincident borders, orient the components. The counts are in field data (RepairNonManifoldEdges, ...) and the result is measured against the repaired input. Off: a non-manifold input is an error that gives its counts.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LloydIterations" command="SetLloydIterations" number_of_elements="1"
                         default_values="5" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="10000"/>
        <Documentation>Lloyd iterations before L-BFGS.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LBFGSIterations" command="SetLBFGSIterations" number_of_elements="1"
                         default_values="30" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="10000"/>
        <Documentation>L-BFGS iterations.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeQuality" command="SetComputeQuality" number_of_elements="1"
                         default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Measure the result against the input (Remesh Quality).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RandomSeed" command="SetRandomSeed" number_of_elements="1"
                         default_values="1" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="2147483647"/>
        <Documentation>Seed of the initial sampling: the same value gives the same output.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="WeldPoints" command="SetWeldPoints" number_of_elements="1"
                         default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Merge the input's coincident points before remeshing: an STL triangle soup or an OBJ split along its texture seams is one surface again. Field data WeldedPoints and WeldDroppedFaces (triangles that lost a corner) say what was merged.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="WeldTolerance" command="SetWeldTolerance" number_of_elements="1"
                            default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Points closer than this fraction of the bounding-box diagonal are merged (each into the first point, in input order, within that distance of it); 0 merges points with equal coordinates only.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="WeldPoints" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="TransferAttributes" command="SetTransferAttributes" number_of_elements="1"
                         default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Carry the input's point and cell arrays over to the output: float and double point arrays are interpolated (barycentric, at the closest input point), other point arrays (integers, colours) take the value of the nearest input vertex, cell arrays the value of the input triangle closest to each output triangle's centroid. Names are kept; KappaCVT's own arrays (LFS, SegmentId, ...) are not carried over.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1024"/>
        <Documentation>Threads (0: all cores). The output does not depend on it.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Remeshing"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
