// The compiled-once form (include/storesep/core/config.hpp): aero/full_potential/ the volume
// potential's velocity lookup.
#include "storesep/aero/full_potential/impl/volume_source_field.ipp"
