# The study: every paper scene and every sweep. `snakemake -c2` runs this file.
# A sweep is a block under `sweeps`: a base scene (configs/scenes/<scene>.yaml), the
# parameters it changes (scene key paths, as for `edem run --set`) with a list of values
# or a range, and the metrics to plot. Several parameters make a product of runs.
results: results
figures: paper-figures
solver: build/release/solver/edem

scenes:
  - fig2_continuous_to_discrete
  - fig3_case1
  - fig3_case2
  - fig3_case3
  - fig4_shapes
  - fig5_medium
  - fig8_model1
  - fig9_model2
  - fig10_irregular

# Extra --set overrides per scene (none for the full study).
scene_overrides: {}

sweeps:
  table4_beta_between:
    scene: fig10_irregular
    parameters:
      pore_spring_sets.between.beta: [1.001, 1.005, 1.02, 1.1]
    metrics: [broken_between, bodies, max_runout]
  table4_kpn_between:
    scene: fig10_irregular
    parameters:
      pore_spring_sets.between.k_pn: {range: [4.5e+4, 4.5e+6], num: 3, scale: log}
    metrics: [broken_between, broken_inside, max_runout]
  table4_cohesion_inside:
    scene: fig10_irregular
    parameters:
      pore_spring_sets.inside.cohesion: {range: [3.0e+5, 3.0e+6], num: 4, scale: log}
    metrics: [broken_inside, max_split_cdes, first_inside_break_time]
  table3_mu:
    scene: fig8_model1
    parameters:
      materials.table3.mu: [0.3, 0.6, 1.0]
    metrics: [max_runout, cdes_rotated_over_45deg]
  table1_dt:
    scene: fig3_case2
    parameters:
      time.dt: [1.25e-4, 2.5e-4, 5.0e-4, 1.0e-3]
    metrics: [max_energy_error]
  table1_kpn_damping:
    scene: fig3_case1
    parameters:
      pore_spring_sets.table1.k_pn: [1.0e+5, 3.0e+5, 1.0e+6]
      materials.table1.eta_en: [0.0, 200.0]
    metrics: [max_runout, max_energy_error]
