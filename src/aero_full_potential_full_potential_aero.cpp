// The compiled-once form (include/storesep/core/config.hpp): aero/full_potential/ the store-load
// model of the coupled full-potential method (full_potential_aero.hpp).
#include "storesep/aero/full_potential/impl/full_potential_aero.ipp"
