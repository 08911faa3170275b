#include "vtkKappaCVTAttributeTransfer.h"

#include "vtkKappaCVTInputMesh.h"
#include "vtkKappaCVTMeshAdapter.h"

#include "vtkAbstractArray.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include "kcvt/attribute_transfer.h"
#include "kcvt/names.h"

namespace
{
/// Whether \p a is carried over into \p target (see the class comment).
bool Transferable(vtkAbstractArray* a, vtkIdType tuples, vtkFieldData* target)
{
  return a && a->GetName() && a->GetNumberOfTuples() == tuples &&
    !kcvt::names::is_stage_array(a->GetName()) && !target->HasArray(a->GetName());
}

vtkSmartPointer<vtkAbstractArray> NewLike(vtkAbstractArray* a, vtkIdType tuples)
{
  auto out = vtk::TakeSmartPointer(a->NewInstance());
  out->SetName(a->GetName());
  out->SetNumberOfComponents(a->GetNumberOfComponents());
  for (int c = 0; c < a->GetNumberOfComponents(); ++c)
  {
    if (const char* name = a->GetComponentName(c))
    {
      out->SetComponentName(c, name);
    }
  }
  out->SetNumberOfTuples(tuples);
  return out;
}

/// Adds \p target to \p out with the attribute roles (active scalars, normals, texture
/// coordinates, ...) \p source has in \p in: the writers (PLY, OBJ) look for those.
void AddWithRoles(vtkDataSetAttributes* in,
  vtkAbstractArray* source,
  vtkDataSetAttributes* out,
  vtkAbstractArray* target)
{
  out->AddArray(target);
  for (int role = 0; role < vtkDataSetAttributes::NUM_ATTRIBUTES; ++role)
  {
    if (in->GetAbstractAttribute(role) == source)
    {
      out->SetActiveAttribute(target->GetName(), role);
    }
  }
}

bool Interpolated(vtkAbstractArray* a)
{
  return a->GetDataType() == VTK_FLOAT || a->GetDataType() == VTK_DOUBLE;
}

void TransferPointArrays(vtkPolyData* input,
  const vtkKappaCVTInputMesh& mesh,
  const kcvt::AttributeTransfer& t,
  vtkPolyData* output)
{
  vtkPointData* in = input->GetPointData();
  vtkPointData* out = output->GetPointData();
  const vtkIdType n = output->GetNumberOfPoints();
  std::vector<vtkSmartPointer<vtkAbstractArray>> arrays;
  for (int a = 0; a < in->GetNumberOfArrays(); ++a)
  {
    if (Transferable(in->GetAbstractArray(a), input->GetNumberOfPoints(), out))
    {
      arrays.push_back(in->GetAbstractArray(a));
    }
  }
  vtkCellArray* polys = input->GetPolys();
  vtkNew<vtkIdList> corners;
  for (vtkSmartPointer<vtkAbstractArray>& source : arrays)
  {
    auto target = NewLike(source, n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      const auto p = static_cast<std::size_t>(i);
      // The mesh face's corners are the polygon's points in the same order.
      polys->GetCellAtId(static_cast<vtkIdType>(mesh.Maps().face_origin[t.point_face[p]]), corners);
      if (Interpolated(source))
      {
        double w[3] = { t.point_weights[p][0], t.point_weights[p][1], t.point_weights[p][2] };
        target->InterpolateTuple(i, corners, source, w);
      }
      else
      {
        target->SetTuple(i, corners->GetId(t.nearest_corner(p)), source);
      }
    }
    AddWithRoles(in, source, out, target);
  }
}

void TransferCellArrays(vtkPolyData* input,
  const vtkKappaCVTInputMesh& mesh,
  const kcvt::AttributeTransfer& t,
  vtkPolyData* output)
{
  vtkCellData* in = input->GetCellData();
  vtkCellData* out = output->GetCellData();
  const vtkIdType n = output->GetNumberOfCells();
  for (int a = 0; a < in->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* source = in->GetAbstractArray(a);
    if (!Transferable(source, input->GetNumberOfCells(), out))
    {
      continue;
    }
    auto target = NewLike(source, n);
    for (vtkIdType f = 0; f < n; ++f)
    {
      target->SetTuple(f, mesh.InputCell(t.face_face[static_cast<std::size_t>(f)]), source);
    }
    AddWithRoles(in, source, out, target);
  }
}
}

//------------------------------------------------------------------------------
void vtkKappaCVTAttributeTransfer::Apply(vtkPolyData* input,
  const vtkKappaCVTInputMesh& mesh,
  vtkPolyData* output,
  int threads)
{
  if (input->GetPointData()->GetNumberOfArrays() + input->GetCellData()->GetNumberOfArrays() == 0)
  {
    return;
  }
  kcvt::TriangleMesh target;
  const auto conversion = vtkKappaCVTMeshAdapter::ToTriangleMesh(output, target);
  if (!conversion.Error.empty() || output->GetNumberOfCells() != output->GetNumberOfPolys())
  {
    return; // not a triangle mesh: nothing this class knows how to carry over
  }
  const kcvt::AttributeTransfer t = kcvt::transfer_attributes(mesh.Mesh(), target, threads);
  TransferPointArrays(input, mesh, t, output);
  TransferCellArrays(input, mesh, t, output);
}
