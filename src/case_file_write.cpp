// The compiled-once form (include/storesep/core/config.hpp): writing case files and run
// summaries (JSON).
#include "storesep/io/case_file/impl/write.ipp"
#include "storesep/io/output/impl/summary_json.ipp"
