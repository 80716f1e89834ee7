target_sources(frictune_tests PRIVATE objective_test.cc bounds_test.cc identifier_test.cc
                                      genetic_identifier_test.cc separable_identifier_test.cc
                                      model_derivatives_test.cc ceres_identifier_test.cc
                                      nlopt_identifier_test.cc uncertainty_test.cc
                                      pipeline_test.cc comparison_test.cc
                                      effects_fit_test.cc inertia_box_test.cc
                                      vector_sincos_test.cc model_residual_test.cc
                                      bounded_least_squares_test.cc position_period_test.cc)
# The fast path's sine and cosine and the Ceres adapters are internal to the library:
# their tests read the private headers.
target_include_directories(frictune_tests PRIVATE ${PROJECT_SOURCE_DIR}/lib/src/identify)
