// The compiled-once form (include/storesep/core/config.hpp): aero/panel/ influence integrals of
// the flat constant-strength source and doublet panel.
#include "storesep/aero/panel/impl/influence.ipp"
