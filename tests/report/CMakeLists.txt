target_sources(frictune_tests PRIVATE fit_json_test.cc output_file_test.cc comparison_report_test.cc
                                      curves_json_test.cc html_report_test.cc
                                      headless_browser.cc report_browser_test.cc)
find_package(ZLIB REQUIRED)
target_link_libraries(frictune_tests PRIVATE ZLIB::ZLIB)
