// The compiled-once form (include/storesep/core/config.hpp): the case registry's Boost.Odeint
// integrators with every controller that goes with them.
#include "storesep/io/case_file/impl/registry_odeint.ipp"
