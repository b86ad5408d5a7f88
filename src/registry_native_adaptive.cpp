// The compiled-once form (include/storesep/core/config.hpp): the case registry's native
// integrators with the fuzzy, K/Q and embedded-error controllers.
#include "storesep/io/case_file/impl/registry_native_adaptive.ipp"
