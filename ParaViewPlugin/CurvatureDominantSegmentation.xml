<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="CurvatureDominantSegmentation" class="vtkCurvatureDominantSegmentation"
                 label="Curvature Dominant Segmentation">
      <Documentation short_help="Cuts the surface into curvature-dominant segments (kappa-CVT)."
                     long_help="Adds the cell array SegmentId: segments in which no ball of radius 2.2 lfs meets a second, disconnected part of the same segment, so that each can be remeshed with few seeds without topological errors.">
        Triangles A and B are incompatible when a ball of radius r_A = 2 RadiusFactor lfs
        centred on A meets B in a part not joined to the centre inside the ball (the two
        sheets of a thin plate). Regions merge until every pair inside a region is
        compatible. LFS comes from the point array LFS (LFS Estimate); without it the
        filter computes it. Output 0: the surface with SegmentId (cells) and
        JunctionValence (points: 3 or more at a junction); field data NumberOfSegments,
        IncompatiblePairs, ... Output 1: the boundary arcs between segments as polylines
        (RegionA, RegionB, Closed). Colour output 0 by SegmentId to see the segments.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A manifold triangle surface; its point array LFS (LFS Estimate) is used when present.</Documentation>
      </InputProperty>
      <OutputPort name="Segments" index="0"/>
      <OutputPort name="Boundaries" index="1"/>
      <IntVectorProperty name="NumberOfSamples" command="SetNumberOfSamples" number_of_elements="1" default_values="2000">
        <IntRangeDomain name="range" min="4" max="10000000"/>
        <Documentation>Seeds the remesh will use: sets the radius cap and the smallest segment worth keeping.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RadiusFactor" command="SetRadiusFactor" number_of_elements="1" default_values="1.1">
        <DoubleRangeDomain name="range" min="0.01" max="100"/>
        <Documentation>alpha of the paper: the ball radius is 2 alpha lfs.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CapRadius" command="SetCapRadius" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Cap the radius at Cap Factor times the predicted seed spacing (fast on large flat or convex parts; off is the paper's mode).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CapFactor" command="SetCapFactor" number_of_elements="1"
                            default_values="2" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.1" max="100"/>
        <Documentation>The cap, in predicted seed spacings.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="CapRadius" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SourceSpacing" command="SetSourceSpacing" number_of_elements="1"
                            default_values="0.125" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Faces are grouped into clusters of radius Source Spacing times the ball radius, and only one face per cluster is tested (0: every face, the paper; slower on fine inputs).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MergeOrder" command="SetMergeOrder" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Boundary Length"/>
          <Entry value="1" text="Sweep"/>
        </EnumerationDomain>
        <Documentation>Merge the neighbours with the longest shared border first (compact segments), or the paper's sweeps.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CompatibilityMode" command="SetCompatibilityMode" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Per Sample"/>
          <Entry value="1" text="Flags"/>
        </EnumerationDomain>
        <Documentation>Exact at the raster samples, or the paper's conservative flags.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MinimumRegionArea" command="SetMinimumRegionArea" number_of_elements="1"
                            default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Segments smaller than this area join a compatible neighbour (0: off).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumRegionSeeds" command="SetMinimumRegionSeeds" number_of_elements="1"
                            default_values="8" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Segments that would get fewer seeds than this join a compatible neighbour.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SmoothingPasses" command="SetSmoothingPasses" number_of_elements="1"
                         default_values="4" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="100"/>
        <Documentation>Boundary smoothing passes after merging (0: the paper).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="WeldPoints" command="SetWeldPoints" number_of_elements="1"
                         default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Merge the input's coincident points before computing: an STL triangle soup or an OBJ split along its texture seams is one surface again. The output keeps the input's points; each gets the values computed at its merged point. Field data WeldedPoints and WeldDroppedFaces (triangles that lost a corner) say what was merged.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="WeldTolerance" command="SetWeldTolerance" number_of_elements="1"
                            default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Points closer than this fraction of the bounding-box diagonal are merged (each into the first point, in input order, within that distance of it); 0 merges points with equal coordinates only.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="WeldPoints" value="1"/>
        </Hints>
      </DoubleVectorProperty>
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
