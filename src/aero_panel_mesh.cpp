// The compiled-once form (include/storesep/core/config.hpp): the panel method's surface paneling
// of the geometry, its mesh checks and the VTK surface writer.
#include "storesep/aero/panel/impl/paneling.ipp"
#include "storesep/aero/panel/impl/mesh_checks.ipp"
#include "storesep/io/output/impl/vtk_surface.ipp"
