target_sources(frictune PRIVATE output_file.cc fit_json.cc fit_table.cc comparison_report.cc)
