target_sources(frictune PRIVATE box_problem.cc genetic_algorithm.cc genetic_operators.cc
                                island_epochs.cc worker_team.cc nlopt_minimizer.cc)
