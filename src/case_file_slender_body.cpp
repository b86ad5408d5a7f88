// The compiled-once form (include/storesep/core/config.hpp): building report 002's slender-body
// model of a case (store geometry, aircraft, flowfield grid).
#include "storesep/io/case_file/impl/build_slender_body.ipp"
