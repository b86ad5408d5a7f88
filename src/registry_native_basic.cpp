// The compiled-once form (include/storesep/core/config.hpp): the case registry's native
// integrators with the fixed and angular-rate-limit controllers (14 simulators).
#include "storesep/io/case_file/impl/registry_native_basic.ipp"
