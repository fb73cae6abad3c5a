# SPDX-License-Identifier: Apache-2.0
# One place for compiler flags shared by every Specula target.
add_library(specula_warnings INTERFACE)
target_compile_options(specula_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-unused-parameter
  # GCC 12 reports false -Wrestrict positives inside std::string concatenation, and warns
  # on C++20 designated initialisers that leave optional members at their defaults.
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict> -Wno-missing-field-initializers)
add_library(Specula::warnings ALIAS specula_warnings)
