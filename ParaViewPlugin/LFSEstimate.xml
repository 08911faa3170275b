<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="LFSEstimate" class="vtkLFSEstimate" label="LFS Estimate">
      <Documentation short_help="Local feature size of every point, from the Voronoi poles."
                     long_help="Adds the point array LFS: the distance to the nearest pole of the surface's Voronoi diagram (an approximation of the medial axis).">
        The points go into a 3D Delaunay triangulation; the poles of each point (its
        farthest Voronoi vertices on either side of the surface, Amenta-Bern) approximate
        the medial axis, and LFS is the distance to the nearest pole, clamped to
        [MinLFSFactor x mean edge length, bounding-box diagonal]. On a thin plate of
        thickness t both sheets get about t/2. Field data: LFSMin, LFSMedian, LFSMax,
        LFSPoles, LFSSeconds. Input: triangles.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A triangle surface.</Documentation>
      </InputProperty>
      <IntVectorProperty name="AddSurfaceSamples" command="SetAddSurfaceSamples"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Add samples on triangles longer than the lfs estimated at each of their corners
          (sampled coarser than their feature size, so the estimate there may be too large)
          and recompute the poles, up to twice. Costs more where parts are thinner than
          their sampling (the Toy Elk: 1.4 s instead of 0.3 s).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SliverAngle" command="SetSliverAngle" number_of_elements="1"
                            default_values="0.01" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="44.9"/>
        <Documentation>Tetrahedra with a dihedral angle below this (degrees) are slivers and give no pole.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinLFSFactor" command="SetMinLFSFactor" number_of_elements="1"
                            default_values="0.1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Lower clamp of LFS as a fraction of the mean edge length (LFS tends to 0 at sharp edges).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="NoiseFilterFactor" command="SetNoiseFilterFactor" number_of_elements="1"
                            default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Poles whose ball is smaller than this factor times the local edge length are dropped as noise (0: off).</Documentation>
      </DoubleVectorProperty>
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
        <Documentation>Threads (0: all cores). The result does not depend on it.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Remeshing"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
