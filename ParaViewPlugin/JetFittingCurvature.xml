<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="JetFittingCurvature" class="vtkJetFittingCurvature" label="Jet Fitting Curvature">
      <Documentation short_help="Principal curvatures and directions by jet fitting."
                     long_help="Adds the point arrays Kappa1, Kappa2, KappaMax, PrincipalDirection1 and PrincipalDirection2, from a least-squares polynomial fit over topological rings.">
        For every point a polynomial height field is fitted (CGAL Monge_via_jet_fitting) to
        the point and its topological rings (never Euclidean neighbours, which jump across
        thin sheets). Kappa1 &gt;= Kappa2 are signed (+1/R on a sphere with outward normals),
        KappaMax = max(|Kappa1|, |Kappa2|) is the curvature the kappa-CVT density uses.
        Input: triangles.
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
      <IntVectorProperty name="FittingDegree" command="SetFittingDegree" number_of_elements="1" default_values="3">
        <IntRangeDomain name="range" min="1" max="4"/>
        <Documentation>Degree of the fitted polynomial (3 gives an O(h^2) curvature error).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MongeDegree" command="SetMongeDegree" number_of_elements="1"
                         default_values="2" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="4"/>
        <Documentation>Degree of the Monge form, at most the fitting degree (2 is enough for curvatures).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MinimumNeighbors" command="SetMinimumNeighbors" number_of_elements="1"
                         default_values="20" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="1000"/>
        <Documentation>Rings are added until the neighbourhood has this many points.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumRings" command="SetMaximumRings" number_of_elements="1"
                         default_values="3" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="20"/>
        <Documentation>At most this many rings for Minimum Neighbors.</Documentation>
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
        <Documentation>Threads (0: all cores). The result does not depend on it.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Remeshing"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
