# A downstream project that uses the installed package, as a user's would, in both forms
# (include/storesep/core/config.hpp): header-only (storesep::storesep, nothing to link) and
# compiled once (storesep::compiled). The same source builds both.
cmake_minimum_required(VERSION 3.20)
project(storesep_consumer LANGUAGES CXX)
find_package(storesep CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)   # the header-only form of the case-file layer needs it
add_executable(storesep_consumer_header_only main.cpp)
target_link_libraries(storesep_consumer_header_only PRIVATE storesep::storesep nlohmann_json::nlohmann_json)
add_executable(storesep_consumer_compiled main.cpp)
target_link_libraries(storesep_consumer_compiled PRIVATE storesep::compiled)
# The shipped case both programs read (the compiled one also runs it).
foreach(t storesep_consumer_header_only storesep_consumer_compiled)
  target_compile_definitions(${t} PRIVATE
    STORESEP_CONSUMER_CASE="${CMAKE_CURRENT_SOURCE_DIR}/../../examples/cases/stroke_study_0_33ft.json")
endforeach()
