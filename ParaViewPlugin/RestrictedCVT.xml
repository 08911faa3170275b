<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="RestrictedCVT" class="vtkRestrictedCVT" label="Restricted CVT">
      <Documentation short_help="Isotropic remesh by a CVT restricted to the surface."
                     long_help="Samples seeds on the surface, optimises their centroidal Voronoi tessellation restricted to it (Lloyd then L-BFGS on the exact restricted Voronoi diagram) and outputs their restricted Delaunay triangulation.">
        The output has one vertex per seed and one triangle per Voronoi vertex on the
        surface, with no repair: its non-manifold faces (see Remesh Quality) are the
        triangulation's own. The density decides where seeds go: Uniform; 1/LFS^2 (needs
        the LFS array of LFS Estimate); sqrt(KappaMax) clamped (needs Jet Fitting
        Curvature: the kappa-CVT density); or a float or double point array. With Per
        Segment and a SegmentId cell array (Curvature Dominant Segmentation), each segment
        is remeshed on its own with its share of the seeds, and the pieces are left for
        the stitcher.
        Field data: CVTEnergy and CVTGradientNorm per iteration, NumberOfSeeds,
        TBPViolations, DuplicateTriangles, SeedsAdded and the time of each stage.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1" optional="1"/>
        <Documentation>A triangle surface.</Documentation>
      </InputProperty>
      <IntVectorProperty name="NumberOfSamples" command="SetNumberOfSamples" number_of_elements="1"
                         default_values="2000">
        <IntRangeDomain name="range" min="4" max="10000000"/>
        <Documentation>Number of seeds, i.e. of output vertices (before topology repair). From 4 to 10^7, whatever the number of input triangles.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="DensityMode" command="SetDensityMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Uniform"/>
          <Entry value="1" text="Inverse LFS Squared"/>
          <Entry value="2" text="Sqrt Curvature"/>
          <Entry value="3" text="Point Array"/>
        </EnumerationDomain>
        <Documentation>
          Where the density comes from: 1, 1/LFS^2 (point array LFS), sqrt of the clamped
          KappaMax (point array KappaMax), or the point array chosen as Density Array.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="DensityArray" label="Density Array" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2" animateable="0"
                            default_values_delimiter=";" default_values=";0;0;0;LFS">
        <!-- Floating-point arrays only: the integer arrays of the pipeline (JunctionValence)
             are labels, not densities. The default is LFS, at points, when the input has it
             (as the VTK class's own default); else the active scalars, else the first array
             listed. The first element (the index 0) is left empty on purpose: ParaView 5.11
             tries it as an array name first and, when the list is empty, would take it,
             naming the array "0". -->
        <ArrayListDomain name="array_list" attribute_type="Scalars" data_type="VTK_DOUBLE VTK_FLOAT"
                         input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The point array used as density in Point Array mode (values must be finite and
          &gt; 0). The list holds the one-component float and double point arrays of the
          input; the default is LFS (LFS Estimate) when the input has it, else the active
          scalars, else the first array of the list.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="DensityMode" value="3"/>
        </Hints>
      </StringVectorProperty>
      <DoubleVectorProperty name="DensityExponent" command="SetDensityExponent" number_of_elements="1"
                            default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>The density is raised to this power.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="LloydIterations" command="SetLloydIterations" number_of_elements="1"
                         default_values="5" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="10000"/>
        <Documentation>Lloyd iterations before L-BFGS.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LBFGSIterations" command="SetLBFGSIterations" number_of_elements="1"
                         default_values="30" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="10000"/>
        <Documentation>L-BFGS iterations on the CVT energy.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ProjectToSurface" command="SetProjectToSurface" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Move the output vertices onto the input surface (closest point) instead of keeping the seeds.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PreserveBoundary" command="SetPreserveBoundary" number_of_elements="1"
                         default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Keep the input's border loops: the seeds of the cells that meet a border loop go onto it (as many as a 1D CVT of the density along the loop takes, at least three per loop, out of NumberOfSamples) and slide along it only, so the output's border vertices lie on the input's border and its border edges follow it; a hole smaller than the spacing keeps its loop. Per segment, only the input's own border counts, not the borders between segments. Off: the paper's CVT, whose border cells keep their seeds inside.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FitToSurface" command="SetFitToSurface" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Then offset the vertices along their normals so that the triangles straddle the input surface instead of cutting chords under it (least squares; about half the distance to the surface on smooth parts). Border vertices stay; the connectivity never changes.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RepairTopology" command="SetRepairTopology" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Insert a seed in each extra component of a restricted Voronoi cell and re-optimise (adds vertices).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumRepairRounds" command="SetMaximumRepairRounds" number_of_elements="1"
                         default_values="3" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="100"/>
        <Documentation>At most this many repair rounds.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="RepairTopology" value="1"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="PerSegment" command="SetPerSegment" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>With a SegmentId cell array, remesh each segment on its own (the pieces are not stitched).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RefineShortLoops" command="SetRefineShortLoops" number_of_elements="1"
                         default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Per segment: raise the density around boundary loops shorter than four seed spacings (walls of small holes) and around the narrow spots where two loops come closer than two spacings, so that the cells do not swallow them; the segment gets the extra seeds (at most 1.5x its share; beyond that the rest of the segment gets sparser).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="PerSegment" value="1"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="TopologyRetries" command="SetTopologyRetries" number_of_elements="1"
                         default_values="5" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="20"/>
        <Documentation>Per segment: remesh a segment whose remesh is not homeomorphic to it again, up to this many times: with the spacing halved around the failed try's defects (non-manifold spots, cells that are not disks), or with 1.5x more seeds where it shows none (the first try is kept when none matches). 0: the paper.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="PerSegment" value="1"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="SeedAllocation" command="SetSeedAllocation" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="By Density"/>
          <Entry value="1" text="By Sqrt Density"/>
        </EnumerationDomain>
        <Documentation>Seeds per segment proportional to the integral of the density (the paper) or of its square root.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="PerSegment" value="1"/>
        </Hints>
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
