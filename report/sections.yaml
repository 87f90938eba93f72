# Report texts.  Each intro and caption is a Jinja2 template rendered with value('claim-id')
# and claim('claim-id'); every number shown comes from results/checks.json.
sections:
  - id: backbone
    title: "Pipeline backbone: plants, Riccati layer, single-mode root locus"
    paper: backbone
    show_models: true
    intro: |
      <p>The plants below are built by <code>gncrepro.models.modal_model</code> in the seed's 2&times;2
      block modal form (Eq. 1; states ordered [q<sub>1</sub>, q&#x307;<sub>1</sub>, q<sub>2</sub>, ...]).
      LQR weights follow Eq. 4 (R<sub>xx</sub> = C<sub>z</sub><sup>T</sup>C<sub>z</sub>, R<sub>uu</sub> = &rho;),
      Kalman covariances Eq. 7 (E{ww<sup>T</sup>} = I, E{vv<sup>T</sup>} = &theta;).</p>
      <p>Every Riccati solve scales the input weight out (B/&radic;&rho;, R = I), solves with scipy's
      balanced Hamiltonian-Schur method, refines with two Newton steps in defect-correction form, and
      checks its normalised residual, closed-loop stability and P &ge; 0, raising an error instead
      of returning a wrong answer. Against the cancellation-free closed form of the single-mode ARE
      the largest relative gain error over &rho;, &theta; in [10<sup>-10</sup>, 10<sup>10</sup>] and
      damping 0&ndash;10% is {{ value('riccati-lqr-gain-closed-form') | sci }}
      (Kalman: {{ value('riccati-kalman-gain-closed-form') | sci }}); the largest residual is
      {{ value('riccati-residual') | sci }}.</p>
    figures:
      - id: riccati_accuracy
        alt: "relative LQR gain error against rho for three outputs"
        caption: |
          <b>The Riccati layer is exact to rounding over twenty decades of &rho;; the unrefined
          Schur solution is not.</b> Relative error of the LQR gain of one mode against the
          closed form, gncrepro's <code>lqr</code> (solid, largest
          {{ value('riccati-lqr-gain-closed-form') | sci }}) and <code>control.lqr</code> (dashed,
          the call a user would make; largest error
          {{ [result('results/tables/riccati_check/single_mode_position.json', 'summary.max_python_control_gain_error'),
              result('results/tables/riccati_check/single_mode_velocity.json', 'summary.max_python_control_gain_error'),
              result('results/tables/riccati_check/single_mode_mixed.json', 'summary.max_python_control_gain_error')] | max | sci }}),
          for damping 0 to 10% (colour). The Schur solution alone drifts at both ends: for the undamped
          mode at large &rho; and for every mode at very small &rho;, while its normalised residual stays
          small. A residual alone does not certify the gain; the layer therefore refines with Newton
          steps and is checked against the closed form. Exact agreement is drawn at 10<sup>-17</sup>.
        code: [workflow/scripts/riccati_check.py, src/gncrepro/studies/riccati_check.py,
               src/gncrepro/figures/riccati_check.py]
      - id: root_locus
        alt: "LQR root locus of one mode in the s-plane for three outputs"
        caption: |
          <b>As &rho; falls the LQR poles leave the lightly damped open-loop poles (&times;) and end on
          the mirrored zeros (&#9675;) or at infinity.</b> One mode (&omega; = 1 rad/s, b = 1), weights
          of Eq. 4, &rho; swept logarithmically, one curve per open-loop damping ratio. Position output:
          no finite zero, both poles leave along &plusmn;135&deg; (relative degree two). Velocity output:
          the zero at s = 0 captures one pole. Mixed output: the pole tends to the zero at s = &minus;1
          and the other runs to &minus;&infin;. Poles from the Riccati layer; they match the closed form
          to {{ value('root-locus-solver-vs-closed-form') | sci }} relative.
        code: [workflow/scripts/root_locus.py, src/gncrepro/studies/root_locus.py,
               src/gncrepro/figures/root_locus.py]
      - id: root_locus_rates
        alt: "distances of the poles from their limits against rho, log-log"
        caption: |
          <b>The poles reach their limits at the rates the closed form predicts.</b> Top: distance from the
          open-loop poles (solid) and its leading-order asymptote (dashed): &rho;<sup>-1</sup> for a damped
          mode, whose real part is b&middot;k<sub>q&#x307;</sub>/2 with the velocity gain of Eq. 14, and
          &rho;<sup>-1/2</sup> for the undamped mode, the regime of MacMartin's Eq. 11 (largest slope error
          {{ value('root-locus-expensive-rate') | sci }}, largest asymptote error
          {{ value('root-locus-expensive-asymptote') | sci }} relative at the largest &rho;). The undamped
          curve crosses into the damped curves where &beta; = b&sup2;/&rho; becomes comparable to
          (&zeta;&omega;)&sup2;. Bottom: the fast pole's radius against the Butterworth radius (dashed;
          error {{ value('root-locus-cheap-radius') | sci }}), and the slow pole's distance from the mirrored
          zero (dotted): &rho;<sup>1</sup> for the zero at &minus;1 but &rho;<sup>1/2</sup> for the zero on
          the imaginary axis (largest slope error {{ value('root-locus-cheap-finite-rate') | sci }}).
        code: [workflow/scripts/root_locus.py, src/gncrepro/studies/root_locus.py,
               src/gncrepro/figures/root_locus.py]
  - id: pole-assignment
    title: "LQR pole assignment with a nonnegative-definite weighting matrix"
    paper: pole-assignment
    intro: |
      <p>Only the conclusion of this note survives in the seed: a weighting matrix that places the LQR
      poles while staying nonnegative definite "by controlling its eigenvalues", for multi-input
      systems, keeping LQR's margins. <code>gncrepro.lq.poles.lqr_pole_assignment</code> rebuilds such a
      method in the pole-shifting tradition (Solheim 1972): one real eigenvalue, or one complex pair, at a
      time, each step adding W Q&#771; W<sup>T</sup> with Q&#771; &ge; 0 on the step's left invariant
      subspace W, so that Q = &Sigma; W Q&#771; W<sup>T</sup> &ge; 0 and the Riccati solutions add up.
      A real eigenvalue &lambda; moves alone only to &mu; &le; &minus;|&lambda;|; a pair is a 2&times;2 inverse
      LQR problem (closed-form spectral factor when one input acts on it, a search over a conic otherwise).
      Requests violating the return-difference inequality |&Delta;<sub>cl</sub>(j&omega;)| &ge;
      |&Delta;<sub>ol</sub>(j&omega;)| are refused before any work; every returned Q is re-solved by the
      independent Riccati layer and its poles compared with the targets.</p>
      <p><b>Findings.</b> Q stays nonnegative definite (worst min eig(Q)/||Q|| =
      {{ value('pa-q-nonnegative') | sci }}), the LQR margins hold (worst &sigma;<sub>min</sub>(I + L) =
      {{ value('pa-return-difference-margin') | sci }}, worst phase margin
      {{ value('pa-phase-margin') | sci }}&deg;), and no request returned a wrong or indefinite weight
      ({{ value('pa-never-wrong') }} wrong). But the step-wise method does not reach every pole set an LQR
      can have: of targets that are the LQR poles of a random Q<sub>0</sub> &ge; 0 it assigns
      {{ (100 * value('pa-poles-placed-any-lqr-poles')) | round | int }}%, against
      {{ (100 * value('pa-poles-placed-shifted')) | round | int }}% of targets each mode can reach on its own;
      in the structural example it refuses small damping increments
      ({% for r in result('results/tables/pole_assignment/examples.json', 'damping_reach') %}&zeta; =
      {{ r.target_damping }}: {{ 'assigned' if r.assigned else 'refused' }}{% if not loop.last %}, {% endif %}{% endfor %}).
      With one input, where the pole-placement gain is unique, the LQR weight changes nothing about the
      gain (it equals <code>place_poles</code>' to {{ value('pa-single-input-unique-gain') | sci }}); it
      certifies that gain as optimal.</p>
    figures:
      - id: pole_assignment_examples
        alt: "open-loop, target and achieved poles; eigenvalues of Q"
        caption: |
          <b>The targets are reached with a nonnegative-definite Q.</b> Top: open-loop poles (&times;),
          targets (&#9675;) and the poles of the LQR gain of the returned Q, from an independent Riccati
          solve (+). Bottom: the eigenvalues of Q (zero drawn at 10<sup>-17</sup>); rank-deficient Q are
          the rate-like weights a pair needs when one input acts on it. Single-input gain against the
          closed-form spectral factor: {{ value('pa-single-input-spectral-factor') | sci }} relative.
        code: [workflow/scripts/pole_examples.py, src/gncrepro/lq/poles.py,
               src/gncrepro/studies/pole_assignment.py, src/gncrepro/figures/pole_assignment.py]
      - id: pole_assignment_vs_place
        alt: "minimum singular value of the return difference and impulse responses"
        caption: |
          <b>Same poles, different robustness.</b> Top: &sigma;<sub>min</sub>(I + K(j&omega;I &minus; A)<sup>-1</sup>B)
          for the LQR gain of the assigned Q (solid) and scipy's <code>place_poles</code> gain at the same poles
          (dashed). The LQR gain never dips below 1 (the guarantee behind the margins); the placement gain of
          the two-input structural example falls to {{ value('pa-place-lacks-margins') | sci }}. With one input
          the two gains coincide. Bottom: the state norm after an impulse on the inputs: the robust gain is not
          the fastest one.
        code: [workflow/scripts/pole_examples.py, src/gncrepro/studies/pole_assignment.py,
               src/gncrepro/figures/pole_assignment.py]
      - id: pole_assignment_sweep
        alt: "outcome fractions of the random sweep and pole errors"
        caption: |
          <b>What the step-wise method reaches.</b> Random 4-state, 2-input systems (fixed seed) with three
          kinds of targets. Left: fraction assigned to 10<sup>-8</sup>, refused with a reason, or returned
          wrong (none). Every request below the return-difference bound is refused
          ({{ (100 * value('pa-infeasible-refused')) | round | int }}%). Right: the pole errors of the assigned
          cases.
        code: [workflow/scripts/pole_sweep.py, src/gncrepro/lq/poles.py,
               src/gncrepro/studies/pole_assignment.py, src/gncrepro/figures/pole_assignment.py]
  - id: campbell-crawley
    title: "Campbell & Crawley: asymptotic LQ control for lightly damped structures"
    paper: campbell-crawley
    status: "Section III (issue 3) and Section IV (issue 4) are not yet regenerated; the plants above are the ones they will use."
    intro: |
      <p>Expensive- and cheap-control LQR asymptotes (Eqs. 8-17), the SISO LQG compensator (Eqs. 18-24)
      and its low- and high-gain asymptotes (Eqs. 25-30).</p>
  - id: tether
    title: "Kokubun, Anazawa & Fujii: real-time optimal control of a tethered subsatellite"
    paper: tether
    status: "Not yet regenerated: open issue 5 (continuation/GMRES receding-horizon control)."
    intro: |
      <p>Dimensionless in-plane tether dynamics (Eqs. 1-2) and the cost of Eq. 3.</p>
