target_sources(frictune PRIVATE objective.cc bounds.cc identifier.cc genetic_identifier.cc
                               initial_guess.cc stribeck_derivatives.cc ceres_identifier.cc
                               nlopt_identifier.cc separable_identifier.cc uncertainty.cc
                               pipeline.cc comparison.cc)
