// The compiled-once form (include/storesep/core/config.hpp): building a parsed case (mass
// properties, flight, ejector, aero models, report 002's slender-body model).
#include "storesep/io/case_file/impl/build.ipp"
#include "storesep/io/case_file/impl/build_slender_body.ipp"
