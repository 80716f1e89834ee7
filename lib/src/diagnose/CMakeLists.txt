target_sources(frictune PRIVATE binned_structure.cc serial_correlation.cc position_structure.cc
                               residual_structure.cc cross_validation.cc model_score.cc
                               diagnosis.cc diagnosis_json.cc lugre_start.cc)
