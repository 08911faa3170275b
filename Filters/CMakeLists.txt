set(classes
  vtkCurvatureDominantSegmentation
  vtkJetFittingCurvature
  vtkKappaCVTRemesher
  vtkLFSEstimate
  vtkOFFReader
  vtkOFFWriter
  vtkRemeshQuality
  vtkRestrictedCVT
  vtkSegmentStitcher)

set(private_classes
  vtkKappaCVTMeshAdapter)

vtk_module_add_module(KappaCVT::Filters
  CLASSES ${classes}
  NOWRAP_HEADERS vtkKappaCVTArrayNames.h
  PRIVATE_HEADERS vtkKappaCVTFilterHelpers.h
  PRIVATE_CLASSES ${private_classes})
# Core stays a private dependency: no installed header of this module includes kcvt/.
vtk_module_link(KappaCVT::Filters PRIVATE KappaCVT::Core)
