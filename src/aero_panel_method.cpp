// The compiled-once form (include/storesep/core/config.hpp): the Morino panel method (influence
// fill, LU factorisation, solutions and field velocities) and its pressure loads.
#include "storesep/aero/panel/impl/assembly.ipp"
#include "storesep/aero/panel/impl/panel_method.ipp"
#include "storesep/aero/panel/impl/pressure_loads.ipp"
