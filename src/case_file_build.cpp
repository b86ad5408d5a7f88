// The compiled-once form (include/storesep/core/config.hpp): building a parsed case (mass
// properties, flight, ejector, aero models).
#include "storesep/io/case_file/impl/build.ipp"
