/**
 * @file   vtkKappaCVTArrayNames.h
 * @brief  Names of the arrays through which the KappaCVT stages talk (the pipeline contract).
 *
 * Each stage shallow-copies its input and adds arrays with these names; downstream stages
 * pick them with SetInputArrayToProcess, so any array can stand in for them. The names,
 * with every field-data name, are defined once in Core's kcvt/names.h; `kappacvt::arrays`
 * is that namespace.
 */
#ifndef vtkKappaCVTArrayNames_h
#define vtkKappaCVTArrayNames_h

#include "kcvt/names.h" // IWYU pragma: export

namespace kappacvt
{
namespace arrays = kcvt::names;
}

#endif
