// The compiled-once form (include/storesep/core/config.hpp): geometry/ (airfoil sections,
// bodies of revolution, lifting surfaces, fins, racks, carriage clearance).
#include "storesep/geometry/impl/airfoil_section.ipp"
#include "storesep/geometry/impl/body_of_revolution.ipp"
#include "storesep/geometry/impl/carriage_clearance.ipp"
#include "storesep/geometry/impl/ejector_rack.ipp"
#include "storesep/geometry/impl/fin_set.ipp"
#include "storesep/geometry/impl/lifting_surface.ipp"
#include "storesep/geometry/impl/placed_body.ipp"
#include "storesep/geometry/impl/store_geometry.ipp"
