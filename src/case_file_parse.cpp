// The compiled-once form (include/storesep/core/config.hpp): reading case files (units, CSV
// tables, policy names, the JSON reader and its slender-body sections).
#include "storesep/io/case_file/impl/units_spec.ipp"
#include "storesep/io/case_file/impl/csv.ipp"
#include "storesep/io/case_file/impl/policy_catalogue.ipp"
#include "storesep/io/case_file/impl/parse.ipp"
#include "storesep/io/case_file/impl/parse_slender_body.ipp"
