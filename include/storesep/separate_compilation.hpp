#pragma once
/// @file
/// Every definition of the compiled-once form (core/config.hpp): include this header in exactly
/// one source file of a program that defines `STORESEP_SEPARATE_COMPILATION` everywhere, or link
/// the CMake target `storesep::compiled`, which is built from the same implementation files
/// (src/*.cpp, one per concern, so they compile in parallel).

#include "storesep/core/config.hpp"

#if !defined(STORESEP_SEPARATE_COMPILATION)
#  error "storesep/separate_compilation.hpp is for the compiled-once form: define STORESEP_SEPARATE_COMPILATION in every translation unit (the header-only form needs no such file)"
#endif

// One line per implementation file; src/*.cpp include the same files.
