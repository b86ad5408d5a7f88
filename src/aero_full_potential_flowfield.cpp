// The compiled-once form (include/storesep/core/config.hpp): aero/full_potential/ the solved
// field as an AircraftFlowfield.
#include "storesep/aero/full_potential/impl/full_potential_flowfield.ipp"
