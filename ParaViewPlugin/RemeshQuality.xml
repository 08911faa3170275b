<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="RemeshQuality" class="vtkRemeshQuality" label="Remesh Quality">
      <Documentation short_help="Table 1 metrics of a remesh against its reference."
                     long_help="Measures a remeshed surface against the reference it was made from: topological errors, homeomorphism, Hausdorff distances and triangle quality.">
        Input is the remeshed surface W, Reference the original surface S (triangles).
        The output is W with cell arrays Quality (6/sqrt(3) inradius / longest edge),
        MinAngle (degrees) and NonManifold (1 on faces that touch a non-manifold edge or
        vertex), and field data: errors, the topology of W and S (Components,
        BoundaryLoops, EulerCharacteristic, ...), Homeomorphic, H_mean, H_RMS, H_max
        (distance S to W over the diagonal of S's bounding box; _WS for W to S),
        FeatureEdges, FeatureDistance_mean and FeatureDistance_max (distance from the
        sharp edges of S to W over the same diagonal), BorderDistance_max and
        BorderVerticesOff (the border vertices of W against the border of S: the largest
        distance, and how many are off it), Q_min, Q_ave, theta_min and
        theta_min_ave. Open the Spreadsheet view on Field Data
        to read them.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The remeshed surface W (triangles).</Documentation>
      </InputProperty>
      <InputProperty name="Reference" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The reference surface S the remesh approximates (triangles).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="SamplesPerFace" command="SetSamplesPerFace"
                            number_of_elements="1" default_values="10">
        <DoubleRangeDomain name="range" min="1" max="1000"/>
        <Documentation>
          Distance samples per face of the larger mesh (vertices, edges and faces are
          sampled, as Metro does). More samples give steadier H values and take longer.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FeatureAngle" command="SetFeatureAngle"
                            number_of_elements="1" default_values="40"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>
          Sharp edges of the reference whose distance to the remesh is measured
          (FeatureDistance_mean, length-weighted, and FeatureDistance_max, over the
          reference's bounding-box diagonal; FeatureEdges counts them): edges whose two
          faces' normals are more than this many degrees apart. 0 measures none; a
          reference without sharp edges gives 0.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ComputeReverseDistance" command="SetComputeReverseDistance"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Also measure the distance from W to S (H_mean_WS, H_RMS_WS, H_max_WS).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="WeldPoints" command="SetWeldPoints" number_of_elements="1"
                         default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Merge the coincident points of both inputs before measuring: a triangle soup is measured as the surface it describes. Field data WeldedPoints (remeshed surface) and ReferenceWeldedPoints (reference). The cell arrays stay per input cell.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="WeldTolerance" command="SetWeldTolerance" number_of_elements="1"
                            default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Points closer than this fraction of the bounding-box diagonal are merged (each into the first point, in input order, within that distance of it); 0 merges points with equal coordinates only.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="WeldPoints" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1024"/>
        <Documentation>Threads for the distance queries (0: all cores). The result does not depend on it.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Remeshing"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
