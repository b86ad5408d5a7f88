// The compiled-once form (include/storesep/core/config.hpp): the case runner's pipeline and its
// output files (CSV writers, output directory, interrupt handling), the registry's entry point.
#include "storesep/io/output/impl/csv_comments.ipp"
#include "storesep/io/output/impl/interrupt.ipp"
#include "storesep/io/output/impl/progress_line.ipp"
#include "storesep/io/output/impl/output_directory.ipp"
#include "storesep/io/output/impl/trajectory_csv.ipp"
#include "storesep/io/output/impl/loads_csv.ipp"
#include "storesep/io/output/impl/run_case.ipp"
#include "storesep/io/case_file/impl/registry.ipp"
