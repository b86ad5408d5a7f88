#pragma once
/// @file
/// Header-only or compiled once: the choice Boost.Asio (`BOOST_ASIO_SEPARATE_COMPILATION`) and
/// fmt (`FMT_HEADER_ONLY`) offer.
///
/// The non-template, double-only code (the aircraft model, the lattice and body kernels, the
/// case-file layer) is declared in its header and defined in an implementation file beside it,
/// `<folder>/impl/<name>.ipp`.
///
/// - **Header-only** (the default): each header includes its `.ipp` at its end and every
///   definition is `inline` (`STORESEP_DECL`). Nothing to link.
/// - **Compiled once**: define `STORESEP_SEPARATE_COMPILATION` in every translation unit and
///   link the definitions, either the CMake target `storesep::compiled` (what the project's
///   own tests, examples and runner use) or one source file of your own that includes
///   `storesep/separate_compilation.hpp` (the Boost.Asio way).

#if defined(STORESEP_SEPARATE_COMPILATION)
#  define STORESEP_DECL
#else
#  define STORESEP_HEADER_ONLY 1
#  define STORESEP_DECL inline
#endif
