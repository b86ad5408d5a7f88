// The compiled-once form of storesep (include/storesep/core/config.hpp): this file only checks
// that the target is built with STORESEP_SEPARATE_COMPILATION; the definitions are in the
// other files of src/.
#include "storesep/core/config.hpp"

#if !defined(STORESEP_SEPARATE_COMPILATION)
#  error "src/ is the compiled-once form: build it with STORESEP_SEPARATE_COMPILATION (CMake target storesep::compiled)"
#endif
