# SPDX-License-Identifier: Apache-2.0
# specula_benchmark: `specula bench`, run time against error. It runs `specula render` and
# POV-Ray (validation's runner) on the scenes of bench/scenes/, measures the error with
# validation's metrics and writes bench.json and bench.html. The Google Benchmark programs
# are bench/'s.
add_library(specula_benchmark STATIC
  bench_front.cpp
  bench_html.cpp
  bench_points.cpp
  bench_references.cpp
  bench_report.cpp
  bench_run.cpp
  bench_spec.cpp
)
add_library(Specula::benchmark ALIAS specula_benchmark)
target_compile_definitions(specula_benchmark PRIVATE SPECULA_VERSION="${PROJECT_VERSION}")
target_link_libraries(specula_benchmark PUBLIC specula_validation specula_sceneio
  PRIVATE specula_report specula_translator specula_warnings)
