# The claims ledger: every checked quantity (see src/gncrepro/claims.py for the format).
# closed-form / independent / regression entries are enforced by `gncrepro-check` (CI);
# paper entries get a reported verdict.

# --- The Riccati layer against the single-mode closed forms (gncrepro.lq.single_mode) -----
- id: riccati-lqr-gain-closed-form
  paper: backbone
  equation: "Eqs. 5-6"
  statement: "LQR gain of one mode from the Riccati layer equals the closed form of the 2x2 ARE (symmetric root locus), for rho from 1e-10 to 1e10 and damping 0 to 10%."
  kind: closed-form
  result:
    files: &rc_files
      - results/tables/riccati_check/single_mode_position.json
      - results/tables/riccati_check/single_mode_velocity.json
      - results/tables/riccati_check/single_mode_mixed.json
    key: summary.max_gain_error
    reduce: max
  reference: 0.0
  tolerance: 1.0e-12
  reason: "Largest relative error ||K - K_cf|| / ||K_cf|| over the sweep. The closed form is free of cancellation, so both sides are accurate to a few ulp; 1e-12 allows ~4500 eps and still catches the 1e-6 error of an unrefined Schur solve."
- id: riccati-lqr-solution-closed-form
  paper: backbone
  equation: "Eq. 6"
  statement: "Stabilizing Riccati solution P of one mode equals its closed form over the same sweep."
  kind: closed-form
  result:
    files: *rc_files
    key: summary.max_riccati_error
    reduce: max
  reference: 0.0
  tolerance: 1.0e-9
  reason: "Relative Frobenius error of P. The closed form's p11 = 2 z w p12 + w^2 p22 - c_q c_qd + b^2 p12 p22 / rho cancels O(1) terms when P -> 0 (rho = 1e-10, P ~ 1e-5), losing ~5 digits when c_q c_qd != 0: about 2e-11 is expected, 1e-9 leaves margin."
- id: riccati-kalman-gain-closed-form
  paper: backbone
  equation: "Eq. 7 (dual ARE)"
  statement: "Kalman gain of one mode (E{ww^T} = 1, E{vv^T} = theta) equals the closed form, theta from 1e-10 to 1e10."
  kind: closed-form
  result:
    files: *rc_files
    key: summary.max_kalman_gain_error
    reduce: max
  reference: 0.0
  tolerance: 1.0e-12
  reason: "Same argument as the LQR gain: the filter's error polynomial is the LQR one with beta = b_w^2 / theta, and the gain follows from a well-conditioned 2x2 solve."
- id: riccati-residual
  paper: backbone
  equation: "Eq. 6"
  statement: "Normalised residual ||A^T P + P A + Q - P G P|| / (||Q|| + 2 ||A|| ||P|| + ||P G P||) of every LQR and Kalman solve in the sweep."
  kind: closed-form
  result:
    files: *rc_files
    key: summary.max_residual
    reduce: max
  reference: 0.0
  tolerance: 1.0e-13
  reason: "The exact residual is 0; a backward-stable solve leaves O(eps) = 2.2e-16. 1e-13 (450 eps) is far tighter than the solver's own failure bound (1e-10), so drift is caught before the solver would refuse."

# --- Single-mode LQR root locus ------------------------------------------------------------
- id: root-locus-solver-vs-closed-form
  paper: backbone
  equation: "Eqs. 4-6"
  statement: "Closed-loop poles eig(A - B K) from the Riccati layer match the closed-form poles of s^2 + a1 s + a0 at every rho and damping of the root-locus study."
  kind: closed-form
  result:
    files: &rl_files
      - results/tables/root_locus/single_mode_position.json
      - results/tables/root_locus/single_mode_velocity.json
      - results/tables/root_locus/single_mode_mixed.json
    key: summary.max_pole_error
    reduce: max
  reference: 0.0
  tolerance: 1.0e-12
  reason: "Pole distance relative to the pole magnitude; eigenvalues of a 2x2 matrix with an accurate gain are accurate to a few ulp unless the pair is nearly double (the double real root near the breakaway point costs up to sqrt(eps) in theory; the sweep does not land on it)."
- id: root-locus-expensive-rate
  paper: backbone
  equation: "limit rho -> inf"
  statement: "As rho -> inf the poles tend to the open-loop poles, with distance ~ rho^-1 for a damped mode and ~ rho^-1/2 for an undamped one (closed form)."
  kind: closed-form
  result:
    files: *rl_files
    key: summary.max_expensive_slope_error
    reduce: max
  reference: 0.0
  tolerance: 1.0e-3
  reason: "Largest |fitted log-log slope - predicted slope| over the top decade of rho. The next-order term is relatively beta / (z w)^2 <= 4e-4 at rho = 1e7 and z = 0.5%; 1e-3 bounds it."
- id: root-locus-expensive-asymptote
  paper: backbone
  equation: "limit rho -> inf; Eq. 14"
  statement: "At the largest rho the distance to the open-loop poles equals its leading-order closed form (first order in beta = b^2/rho; for a damped mode the real part is b k_qdot / 2 with k_qdot of Eq. 14)."
  kind: closed-form
  result:
    files: *rl_files
    key: summary.max_expensive_ratio_error
    reduce: max
  reference: 0.0
  tolerance: 1.0e-3
  reason: "|measured / predicted - 1| at rho = 1e8; the neglected terms are O(beta / (z w)^2) = 4e-5 for z = 0.5% (O(sqrt(beta)) = 1e-4 relative for z = 0)."
- id: root-locus-cheap-finite-rate
  paper: backbone
  equation: "limit rho -> 0"
  statement: "As rho -> 0 the finite pole tends to the mirrored zero: distance ~ rho for a zero off the imaginary axis (mixed output, zero at -1), ~ rho^1/2 for the zero at s = 0 (velocity output)."
  kind: closed-form
  result:
    files:
      - results/tables/root_locus/single_mode_velocity.json
      - results/tables/root_locus/single_mode_mixed.json
    key: summary.max_cheap_finite_slope_error
    reduce: max
  reference: 0.0
  tolerance: 1.0e-3
  reason: "Fitted slope over the bottom decade of rho; the next-order correction is O(sqrt(rho)) relative = 3e-3 at rho = 1e-5, averaged by the fit to well below 1e-3 (measured ~1e-5)."
- id: root-locus-cheap-finite-asymptote
  paper: backbone
  equation: "limit rho -> 0"
  statement: "At the smallest rho the distance of the slow pole from the mirrored zero equals its leading-order closed form."
  kind: closed-form
  result:
    files:
      - results/tables/root_locus/single_mode_velocity.json
      - results/tables/root_locus/single_mode_mixed.json
    key: summary.max_cheap_finite_ratio_error
    reduce: max
  reference: 0.0
  tolerance: 1.0e-3
  reason: "|measured / predicted - 1| at rho = 1e-6; neglected terms are O(sqrt(rho)) = 1e-3 relative at most."
- id: root-locus-cheap-radius
  paper: backbone
  equation: "limit rho -> 0"
  statement: "The remaining poles go to infinity with radius (b^2 c_lead^2 / rho)^(1/(2 r)), r the relative degree (1 for velocity and mixed outputs, 2 for the position output)."
  kind: closed-form
  result:
    files: *rl_files
    key: summary.max_cheap_radius_ratio_error
    reduce: max
  reference: 0.0
  tolerance: 1.0e-3
  reason: "|radius / predicted - 1| at rho = 1e-6; the relative correction is O(omega^2 / a0) = 1e-3 (position) or O(sqrt(rho)) (others)."
- id: root-locus-cheap-angle
  paper: backbone
  equation: "limit rho -> 0"
  statement: "The poles leave along the Butterworth directions: 180 deg for relative degree one, +-135 deg for the position output (relative degree two)."
  kind: closed-form
  result:
    files: *rl_files
    key: summary.max_cheap_angle_error_deg
    reduce: max
  reference: 0.0
  tolerance: 0.1
  reason: "Degrees, at rho = 1e-6; the angle's correction is O(omega^2 / a0) rad = 1e-3 rad = 0.057 deg for the position output, exactly 0 for real poles."

# --- LQR pole assignment with a nonnegative-definite weight ---------------------------------
- id: pa-single-input-spectral-factor
  paper: pole-assignment
  equation: "Conclusion; Kalman's inverse problem"
  statement: "Single input: the gain of the assigned Q equals the LQR gain of the closed-form spectral-factor weight Q = h h^T (N(s) N(-s) = Delta_cl(s) Delta_cl(-s) - Delta(s) Delta(-s))."
  kind: closed-form
  result:
    files: [results/tables/pole_assignment/examples.json]
    key: examples.single_input.spectral_factor_gain_error
  reference: 0.0
  tolerance: 1.0e-10
  reason: "Relative gain difference; the spectral factor goes through polynomial roots of degree 2n - 2 (accurate to ~1e-13 for n = 4), the assignment through 2x2 solves; 1e-10 bounds both."
- id: pa-single-input-unique-gain
  paper: pole-assignment
  equation: "Conclusion"
  statement: "Single input: the pole-placement gain is unique, so the assigned LQR gain equals scipy's place_poles gain (and has the same margins)."
  kind: closed-form
  result:
    files: [results/tables/pole_assignment/examples.json]
    key: examples.single_input.place_gain_error
  reference: 0.0
  tolerance: 1.0e-10
  reason: "Both are the unique solution of the same linear pole-placement equations; rounding only."
- id: pa-infeasible-refused
  paper: pole-assignment
  equation: "return-difference inequality"
  statement: "Targets violating |Delta_cl(j0)| >= |Delta_ol(j0)| (no Q >= 0 can give them) are all refused with the condition named."
  kind: closed-form
  result:
    files: [results/tables/pole_assignment/sweep.json]
    key: infeasible.refused_fraction
  reference: 1.0
  tolerance: 0.0
  reason: "The return-difference inequality |det(I + L(jw))| >= 1 holds for every Q >= 0 (a closed-form bound), and the targets are built to violate it at w = 0 by a factor 2."
- id: pa-never-wrong
  paper: pole-assignment
  equation: "Conclusion"
  statement: "No request, feasible or not, returns a weight whose verified LQR poles miss the targets (every failure is a refusal with a reason)."
  kind: closed-form
  result:
    files: [results/tables/pole_assignment/sweep.json]
    key: total_wrong
  reference: 0
  tolerance: 0
  reason: "Each returned Q is re-solved by the independent Riccati layer and its poles compared with the targets; any miss must raise instead."
- id: pa-q-nonnegative
  paper: pole-assignment
  equation: "Conclusion"
  statement: "\"The proposed method provides a weighting matrix that achieves pole placement for the LQR while making the weighting matrix nonnegative definite by controlling its eigenvalues.\" (nonnegative definiteness)"
  kind: paper
  reading: "min eig(Q) / ||Q|| >= -1e-12 (rounding) for every assigned case: the examples and both feasible sweep families."
  result:
    files:
      - results/tables/pole_assignment/examples.json
      - results/tables/pole_assignment/sweep.json
    key: worst_min_eig_q_rel
    reduce: min
  range: [-1.0e-12, null]
  reason: "Each step adds W Q~ W^T with a nonnegative spectrum; the sum is nonnegative up to rounding."
- id: pa-poles-placed-shifted
  paper: pole-assignment
  equation: "Conclusion"
  statement: "\"... achieves pole placement for the LQR ...\""
  kind: paper
  reading: "targets that each open-loop mode can reach on its own (eigenvalues mirrored into the left half-plane and shifted left), random 4-state 2-input systems: at least 95% assigned to 1e-8."
  result:
    files: [results/tables/pole_assignment/sweep.json]
    key: shifted.assigned_fraction
  range: [0.95, 1.0]
  reason: "The step-wise method is exact on each block it can solve; the remaining cases are refused with a reason."
- id: pa-poles-placed-any-lqr-poles
  paper: pole-assignment
  equation: "Conclusion"
  statement: "\"... achieves pole placement for the LQR ...\""
  kind: paper
  reading: "any pole set that is LQR-optimal for some Q0 >= 0 (the LQR poles of a random Q0), random 4-state 2-input systems: at least 95% assigned."
  result:
    files: [results/tables/pole_assignment/sweep.json]
    key: lqr.assigned_fraction
  range: [0.95, 1.0]
  reason: "A coupled Q0 moves poles in ways one block at a time cannot (for instance lowering a modal frequency slightly); the step-wise method refuses those. With one input the complete closed form (spectral factor) is used as a fallback."
- id: pa-return-difference-margin
  paper: pole-assignment
  equation: "Conclusion"
  statement: "\"The nonnegative definiteness of the weighting matrix ensures desirable properties of the regulator, such as large gain and phase margins.\""
  kind: paper
  reading: "min over w of sigma_min(I + K (jwI - A)^-1 B) >= 1 (computed on a dense grid) for every assigned case, R = I."
  result:
    files:
      - results/tables/pole_assignment/examples.json
      - results/tables/pole_assignment/sweep.json
    key: worst_sigma_min
    reduce: min
  range: [0.999999, null]
  reason: "LQR with R = I satisfies (I + L)^H (I + L) >= I; the 1e-6 allowance covers the grid and the Riccati solve."
- id: pa-phase-margin
  paper: pole-assignment
  equation: "Conclusion"
  statement: "\"... large gain and phase margins.\" (phase margin of each loop, the others closed)"
  kind: paper
  reading: "phase margin >= 60 deg in every loop of every assigned case (the LQR guarantee)."
  result:
    files:
      - results/tables/pole_assignment/examples.json
      - results/tables/pole_assignment/sweep.json
    key: worst_phase_margin_deg
    reduce: min
  range: [60.0, null]
  reason: "sigma_min(I + L) >= 1 implies at least 60 degrees of phase margin and a gain margin of [1/2, inf) in each loop."
- id: pa-multi-input
  paper: pole-assignment
  equation: "Conclusion"
  statement: "\"Therefore, the method is a useful pole-assignment method for multi-input state feedback control systems.\""
  kind: paper
  reading: "both configured multi-input examples (real targets; structural damping to 10%) are assigned with Q >= 0 and their margins met."
  result:
    files: [results/tables/pole_assignment/examples.json]
    key: multi_input_examples_assigned
  range: [2, null]
  reason: "Counts the multi-input examples whose poles are placed to 1e-8; their margins are checked by pa-return-difference-margin and pa-phase-margin."
- id: pa-place-lacks-margins
  paper: pole-assignment
  equation: "Conclusion (the argument for the method)"
  statement: "Plain pole placement at the same poles does not carry the LQR margins."
  kind: paper
  reading: "scipy's place_poles gain, at the same targets, has min over w of sigma_min(I + L(jw)) < 1 in at least one example."
  result:
    files: [results/tables/pole_assignment/examples.json]
    key: worst_sigma_min_place
  range: [null, 0.999999]
  reason: "With two inputs the placement gain is not unique; place_poles picks one by eigenvector conditioning, not by optimality."
