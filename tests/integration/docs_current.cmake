# SPDX-License-Identifier: Apache-2.0
# ctest driver: docs/plugins.md must be what `specula plugins --markdown` prints today.
# -DEXE=<specula> -DDOC=<docs/plugins.md>
execute_process(COMMAND "${EXE}" plugins --markdown OUTPUT_VARIABLE now RESULT_VARIABLE rc)
file(READ "${DOC}" stored)
if(NOT rc EQUAL 0 OR NOT now STREQUAL stored)
  message(FATAL_ERROR "${DOC} is stale: regenerate it with `build/bin/specula plugins --markdown > docs/plugins.md`")
endif()
