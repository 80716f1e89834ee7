target_sources(frictune PRIVATE drive.cc measurements.cc parse_number.cc csv_text.cc csv_reader.cc
                               speed_sweep.cc differentiate.cc nearest_names.cc)
