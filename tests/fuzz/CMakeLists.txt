# libFuzzer target for the case-file reader (STORESEP_BUILD_FUZZ, clang only; scripts/fuzz.sh).
add_executable(storesep_case_file_fuzz case_file_fuzz.cpp)
target_link_libraries(storesep_case_file_fuzz PRIVATE storesep::storesep nlohmann_json::nlohmann_json)
# UBSan without the alignment, null, object-size and pointer-overflow checks, as the sanitizer
# configuration (top-level CMakeLists.txt: ASan covers them): this one translation unit is the
# whole header-only library and took 317 s of CI with them.
target_compile_options(storesep_case_file_fuzz PRIVATE -Wall -Wextra -fsanitize=fuzzer,address,undefined
                       -fno-sanitize=alignment,null,object-size,pointer-overflow
                       -fno-sanitize-recover=all -fno-omit-frame-pointer)
target_link_options(storesep_case_file_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_compile_definitions(storesep_case_file_fuzz PRIVATE
                           STORESEP_FUZZ_BASE_DIR="${PROJECT_SOURCE_DIR}/examples/cases")
