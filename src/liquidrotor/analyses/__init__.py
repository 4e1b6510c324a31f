"""Analyses of the rotor: the model joined to the engines.

* :mod:`.linear` - fixed-bearing frequencies, static equilibrium, linear stability of the
  balanced rotor, bearing coefficients;
* :mod:`.runup` (on the structure engine of :mod:`.structure_integrator`) - run-up
  simulations (section 3.1);
* :mod:`.postprocess` - envelopes, orbits, spectrograms, the ``ds.runup`` accessor;
* :mod:`.periodic`, :mod:`.branches` - periodic orbits, branches and curves of bifurcations
  (section 3.2);
* :mod:`.quantities` - named scalar quantities of a rotor (onset, first bifurcation, ...);
* :mod:`.liquid`, :mod:`.ring_fit` - linear whirl stability with the continuous liquid model,
  and the ring fitted to it.
"""
