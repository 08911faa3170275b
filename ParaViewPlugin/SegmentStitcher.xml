<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SegmentStitcher" class="vtkSegmentStitcher" label="Segment Stitcher">
      <Documentation short_help="Stitches remeshed segments into one watertight manifold."
                     long_help="Joins the separately remeshed segments (Restricted CVT with Per Segment) along the boundaries of the segmented surface: connector polygons at junctions, minimum-cost strips along arcs and closed loops, a fill for any gap left, then a relaxation of the stitch vertices.">
        Input: the remeshed pieces (cell array SegmentId, one vertex set per piece).
        Surface: the segmented original (Curvature Dominant Segmentation, output 0). The
        result is validated, not trusted: field data Homeomorphic, EulerCharacteristic and
        ReferenceEulerCharacteristic, NonManifoldEdges, BoundaryEdges, OpenHoles, ...; the
        string array StitchMessages names every defect. Cell array StitchFace: 0 piece,
        1 strip, 2 connector, 3 fill.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <!-- ParaView cannot require an array by name: this asks for a one-component cell
             array, which SegmentId is. -->
        <InputArrayDomain name="segment_ids" attribute_type="cell" number_of_components="1"/>
        <Documentation>
          The remeshed pieces (Restricted CVT with Per Segment on), with the cell array
          SegmentId. The GUI offers only polydata with a one-component cell array.
        </Documentation>
      </InputProperty>
      <InputProperty name="Surface" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <!-- ParaView cannot require an array by name. The segmented surface has the
             one-component cell array SegmentId and the point array JunctionValence; the
             segmentation's Boundaries output (port 1, polylines) and the remeshed pieces
             have no point array, so requiring both keeps them out of the input dialog. -->
        <InputArrayDomain name="segment_ids" attribute_type="cell" number_of_components="1"/>
        <InputArrayDomain name="junction_valence" attribute_type="point" number_of_components="1"/>
        <Documentation>
          The segmented original surface: output 0 (Segments) of Curvature Dominant
          Segmentation, with the cell array SegmentId and the point array JunctionValence.
          The GUI offers only polydata with a one-component cell array and a one-component
          point array, which leaves out the segmentation's Boundaries output (port 1) and
          the remeshed pieces.
        </Documentation>
      </InputProperty>
      <IntVectorProperty name="RelaxIterations" command="SetRelaxIterations" number_of_elements="1" default_values="3">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>Relaxation sweeps of the stitch vertices on the surface, raising their worst angles; after them, needle triangles lose their shortest edge and the edges of triangles with Q below 0.7 are flipped where that raises the worse quality of the two triangles; both may change faces of the pieces next to the stitches too (the topology does not change), then the sweeps run again. 0: the paper's stitches, untouched.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FitToSurface" command="SetFitToSurface" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Finally fit the stitched surface to the input. Then offset the vertices along their normals so that the triangles straddle the input surface instead of cutting chords under it (least squares; about half the distance to the surface on smooth parts). Border vertices stay; the connectivity never changes.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="WeldPoints" command="SetWeldPoints" number_of_elements="1"
                         default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Merge the coincident points of the segmented surface (Surface input) before stitching, as the stages before it did. Field data WeldedPoints and WeldDroppedFaces.</Documentation>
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
        <Documentation>Carry the point and cell arrays of the segmented surface (Surface input) over to the output: float and double point arrays are interpolated (barycentric, at the closest surface point), other point arrays take the value of the nearest surface vertex, cell arrays the value of the closest surface triangle. Names are kept; KappaCVT's own arrays (LFS, SegmentId, ...) are not carried over.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1024"/>
        <Documentation>Threads of the surface fit (0: all cores). The output does not depend on it.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ZipMethod" command="SetZipMethod" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Optimal"/>
          <Entry value="1" text="Greedy"/>
        </EnumerationDomain>
        <Documentation>Minimum-cost strips by dynamic programming, or the paper's greedy walk.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Gamma" command="SetGamma" number_of_elements="1"
                            default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>gamma of the triangle cost area x Q^-gamma (paper eq. 6).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CandidatesPerPiece" command="SetCandidatesPerPiece" number_of_elements="1"
                         default_values="4" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="64"/>
        <Documentation>Candidate vertices per further piece of a junction connector (n_alpha).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LookAhead" command="SetLookAhead" number_of_elements="1"
                         default_values="5" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="64"/>
        <Documentation>Zip triangles per arc used to score a connector (n_beta).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SplitBowties" command="SetSplitBowties" number_of_elements="1"
                         default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Duplicate piece vertices whose faces form several fans before stitching.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FillRemainingHoles" command="SetFillRemainingHoles" number_of_elements="1"
                         default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Fill gaps the strips did not close with a min-cost polygon triangulation.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Remeshing"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
