// Compiles tests/support/precompiled.hpp once; every test executable reuses it.
