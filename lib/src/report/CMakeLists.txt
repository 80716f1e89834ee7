target_sources(frictune PRIVATE output_file.cc fit_json.cc fit_table.cc comparison_report.cc
                               curves_json.cc run_info.cc html_report.cc)

# The HTML report's scripts and styles, compiled in as strings (cmake/embed_report_assets.cmake).
set(uplot_dir ${PROJECT_SOURCE_DIR}/third_party/uplot)
set(asset_dir ${CMAKE_CURRENT_SOURCE_DIR}/html)
file(GLOB report_pages CONFIGURE_DEPENDS ${asset_dir}/pages/*.js)
set(report_assets_cc ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cc)
add_custom_command(
  OUTPUT ${report_assets_cc}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${report_assets_cc} -DUPLOT_DIR=${uplot_dir}
          -DASSET_DIR=${asset_dir} -P ${PROJECT_SOURCE_DIR}/cmake/embed_report_assets.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/cmake/embed_report_assets.cmake ${uplot_dir}/uPlot.iife.min.js
          ${uplot_dir}/uPlot.min.css ${uplot_dir}/LICENSE ${asset_dir}/report.css
          ${asset_dir}/report.js ${report_pages}
  COMMENT "Embedding the HTML report's scripts and styles")
# The rule lives in this folder and the target in lib/: a custom target orders the two.
add_custom_target(frictune_report_assets DEPENDS ${report_assets_cc})
add_dependencies(frictune frictune_report_assets)
set_source_files_properties(${report_assets_cc} TARGET_DIRECTORY frictune PROPERTIES GENERATED ON)
target_sources(frictune PRIVATE ${report_assets_cc})
target_include_directories(frictune PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set_source_files_properties(run_info.cc TARGET_DIRECTORY frictune PROPERTIES
                            COMPILE_DEFINITIONS FRICTUNE_VERSION="${PROJECT_VERSION}")
