// The compiled-once form (include/storesep/core/config.hpp): the aircraft's configuration and
// lattice: panels, horseshoes and influence matrix, thickness and body sources (a QR solve).
#include "storesep/aero/aircraft/impl/aircraft_configuration.ipp"
#include "storesep/aero/aircraft/impl/body_sources.ipp"
#include "storesep/aero/aircraft/impl/compressibility.ipp"
#include "storesep/aero/aircraft/impl/lattice_mesh.ipp"
#include "storesep/aero/aircraft/impl/thickness_sources.ipp"
#include "storesep/aero/aircraft/impl/vortex_lattice.ipp"
#include "storesep/aero/aircraft/impl/wlad_configuration.ipp"
