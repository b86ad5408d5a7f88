// The compiled-once form (include/storesep/core/config.hpp): the band field of the coupled
// full potential (aero/full_potential/band_field.hpp).
#include "storesep/aero/full_potential/impl/band_field.ipp"
