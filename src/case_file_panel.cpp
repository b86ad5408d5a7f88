// The compiled-once form (include/storesep/core/config.hpp): building the 3-D panel method's
// store-load model of a case (aero model "panel").
#include "storesep/io/case_file/impl/build_panel.ipp"
