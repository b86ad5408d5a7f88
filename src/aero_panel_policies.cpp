// The compiled-once form (include/storesep/core/config.hpp): the panel method's products, the
// moving-store solver (aero/panel/moving_store.hpp).
#include "storesep/aero/panel/impl/moving_store.ipp"
