target_sources(frictune PRIVATE stribeck.cc parameter_layout.cc effect.cc friction_model.cc
                               effects/stribeck_exponent.cc effects/temperature.cc
                               effects/load_dependent.cc effects/lugre.cc
                               effects/quadratic_viscous.cc effects/position_ripple.cc
                               effects/inertia.cc model_json.cc synthetic.cc)
