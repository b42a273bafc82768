find_package(nlohmann_json 3 REQUIRED)

# The bench report page's template and the vendored Chart.js, compiled into the library.
set(report_assets ${CMAKE_CURRENT_BINARY_DIR}/bench_report_assets.cpp)
pilepick_embed_text(${report_assets} "kBenchReportTemplate=${CMAKE_CURRENT_SOURCE_DIR}/src/bench_report.html" "kChartJs=${PROJECT_SOURCE_DIR}/third_party/chartjs/chart.umd.min.js")

pilepick_module(loop
  src/bench_job.cpp
  src/bench_report.cpp
  src/episode.cpp
  src/episode_job.cpp
  ${report_assets}
)
target_link_libraries(pilepick_loop PUBLIC pilepick::pipeline PRIVATE nlohmann_json::nlohmann_json)
