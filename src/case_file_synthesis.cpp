// The compiled-once form (include/storesep/core/config.hpp): aero model "synthesis" of a case
// file (report 000's data synthesis, io/case_file/aero/synthesis.hpp): reading its sources and
// building them into aero/data_synthesis.hpp.
#include "storesep/io/case_file/impl/parse_synthesis.ipp"
#include "storesep/io/case_file/impl/build_synthesis.ipp"
