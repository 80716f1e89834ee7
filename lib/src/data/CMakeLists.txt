target_sources(frictune PRIVATE drive.cc measurements.cc csv_reader.cc synthetic.cc)
