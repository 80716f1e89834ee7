add_executable(frictune_cli main.cc command.cc identifier_options.cc identify_command.cc
                            compare_command.cc generate_command.cc simulate_command.cc
                            tune_command.cc report_command.cc effects_command.cc model_option.cc
                            diagnose_command.cc batch_command.cc merge_command.cc
                            parse_failure.cc)
set_target_properties(frictune_cli PROPERTIES OUTPUT_NAME frictune)
target_link_libraries(frictune_cli PRIVATE frictune::frictune CLI11::CLI11)
