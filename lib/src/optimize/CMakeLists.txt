target_sources(frictune PRIVATE box_problem.cc genetic_algorithm.cc nlopt_minimizer.cc)
