// The compiled-once form (include/storesep/core/config.hpp): the aircraft model (the LU
// factorisation of the lattice), its flowfield and loads, the critical-Mach estimate, and the
// store-path boxes and poses of the flowfield grid.
#include "storesep/aero/aircraft/impl/aircraft_flowfield.ipp"
#include "storesep/aero/aircraft/impl/critical_mach.ipp"
#include "storesep/aero/aircraft/impl/flowfield_grid.ipp"
#include "storesep/aero/impl/store_path_samples.ipp"
