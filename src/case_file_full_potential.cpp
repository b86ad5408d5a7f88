// The compiled-once form (include/storesep/core/config.hpp): building the coupled full-potential
// flowfield of a case (the slender-body flowfield "full_potential").
#include "storesep/io/case_file/impl/build_full_potential.ipp"
