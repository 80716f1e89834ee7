target_sources(frictune PRIVATE model_data.cc identify_input.cc position_period.cc
                               inertia_estimate.cc objective.cc vectorised_branch.cc
                               vector_sincos.cc bounds.cc
                               identifier.cc genetic_identifier.cc initial_guess.cc
                               model_derivatives.cc bounded_least_squares.cc
                               ceres_identifier.cc nlopt_identifier.cc separable_identifier.cc
                               uncertainty.cc pipeline.cc comparison.cc)
