#include "vtkKappaCVTInputMesh.h"

#include "vtkKappaCVTFilterHelpers.h"
#include "vtkKappaCVTMeshAdapter.h"

#include "vtkAbstractArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkPolyData.h"

#include "kcvt/names.h"

#include <numeric>

//------------------------------------------------------------------------------
std::string vtkKappaCVTInputMesh::Convert(vtkPolyData* input, bool weld, double tolerance)
{
  this->Weld = kcvt::WeldResult{};
  this->WeldAsked = weld;
  kcvt::TriangleMesh mesh;
  const auto conversion = vtkKappaCVTMeshAdapter::ToTriangleMesh(input, mesh);
  if (!conversion.Error.empty())
  {
    return conversion.Error;
  }
  this->PolyOffset = input->GetNumberOfVerts() + input->GetNumberOfLines();
  this->InputPoints = input->GetNumberOfPoints();
  this->InputCells = input->GetNumberOfCells();
  if (weld)
  {
    try
    {
      this->Weld = kcvt::weld_points(mesh, tolerance);
    }
    catch (const std::exception& e)
    {
      return e.what();
    }
    return {};
  }
  kcvt::WeldResult& w = this->Weld;
  w.point_map.resize(mesh.n_vertices());
  std::iota(w.point_map.begin(), w.point_map.end(), 0u);
  w.representative = w.point_map;
  w.face_origin.resize(mesh.n_faces());
  std::iota(w.face_origin.begin(), w.face_origin.end(), 0u);
  w.mesh = std::move(mesh);
  return {};
}

//------------------------------------------------------------------------------
std::vector<double> vtkKappaCVTInputMesh::GatherPoints(vtkDataArray* a) const
{
  const std::vector<std::uint32_t>& rep = this->Weld.representative;
  std::vector<double> v(rep.size());
  for (std::size_t i = 0; i < rep.size(); ++i)
  {
    v[i] = a->GetComponent(static_cast<vtkIdType>(rep[i]), 0);
  }
  return v;
}

//------------------------------------------------------------------------------
std::vector<double> vtkKappaCVTInputMesh::GatherCells(vtkDataArray* a) const
{
  std::vector<double> v(this->Weld.face_origin.size());
  for (std::size_t f = 0; f < v.size(); ++f)
  {
    v[f] = a->GetComponent(this->InputCell(f), 0);
  }
  return v;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkAbstractArray> vtkKappaCVTInputMesh::ScatterPoints(
  vtkAbstractArray* perVertex) const
{
  if (perVertex->GetNumberOfTuples() == this->InputPoints)
  {
    return perVertex; // nothing was welded: one tuple per input point already
  }
  auto out = vtk::TakeSmartPointer(perVertex->NewInstance());
  out->SetName(perVertex->GetName());
  out->SetNumberOfComponents(perVertex->GetNumberOfComponents());
  out->SetNumberOfTuples(this->InputPoints);
  const std::vector<std::uint32_t>& map = this->Weld.point_map;
  for (std::size_t i = 0; i < map.size(); ++i)
  {
    out->SetTuple(static_cast<vtkIdType>(i), static_cast<vtkIdType>(map[i]), perVertex);
  }
  return out;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkDataArray> vtkKappaCVTInputMesh::ScatterCells(vtkDataArray* perFace,
  double fill) const
{
  if (perFace->GetNumberOfTuples() == this->InputCells)
  {
    return perFace;
  }
  auto out = vtk::TakeSmartPointer(perFace->NewInstance());
  out->SetName(perFace->GetName());
  out->SetNumberOfComponents(perFace->GetNumberOfComponents());
  out->SetNumberOfTuples(this->InputCells);
  for (int c = 0; c < out->GetNumberOfComponents(); ++c)
  {
    out->FillComponent(c, fill);
  }
  for (std::size_t f = 0; f < this->Weld.face_origin.size(); ++f)
  {
    out->SetTuple(this->InputCell(f), static_cast<vtkIdType>(f), perFace);
  }
  return out;
}

//------------------------------------------------------------------------------
void vtkKappaCVTInputMesh::AddReport(vtkFieldData* fd, const std::string& prefix) const
{
  if (this->WeldAsked)
  {
    kappacvt::SetFieldValue(
      fd, prefix + kcvt::names::WeldedPoints, static_cast<double>(this->Weld.welded_points));
    kappacvt::SetFieldValue(
      fd, prefix + kcvt::names::WeldDroppedFaces, static_cast<double>(this->Weld.dropped_faces));
  }
}
