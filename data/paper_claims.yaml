# The paper's own claims that figures/claims.md tests, each with the sentence it comes from.
# Same schema and checks as the facts files (data/README.md, data/schemas/facts.schema.json):
# every quote is verbatim from shared/paper/trujillo-herrmann-2003.tex (whitespace-insensitive).
# The ids are the rows of the claims table (workflow/scripts/tabulate_claims.py), its section
# "Against the DEM" included.

paper:
  citation: "L. Trujillo and H. J. Herrmann, Physica A 330 (2003) 519"
  source: "shared/paper/trujillo-herrmann-2003.tex"

reference:
  key: Trujillo03
  number_in_paper: 1
  authors: "Trujillo and Herrmann"
  citation: "L. Trujillo and H. J. Herrmann, Physica A 330 (2003) 519"
  citation_provenance: "The paper itself; number_in_paper is a placeholder (the paper does not cite itself)."

facts:
  - id: tau_above_one
    kind: paper_claim
    statement: "tau = T1(0)/T2(0) > 1: the region with the intruder is hotter."
    section: "Sec. III.C (Energy equipartition breakdown)"
    quote: >-
      since $\lambda_F > \lambda_I$ we can verify that $T_1(0) > T_2(0)$, this means
      $\tau > 1$.

  - id: tau_near_unity_at_e_099
    kind: paper_claim
    statement: "At e = 0.99, tau is nearly constant in phi and very close to 1 (Fig. 2)."
    value: 0.99
    unit: "1 (restitution coefficient)"
    section: "Sec. III.C (Energy equipartition breakdown), Fig. 2"
    quote: "We can see that $\\tau$ is nearly constant and very close to unity when $e=0.99$."

  - id: tau_grows_with_phi
    kind: paper_claim
    statement: "The temperature difference (and tau, Fig. 2) grows with the size ratio phi."
    section: "Sec. III.C (Energy equipartition breakdown), Fig. 2"
    quote: "The granular temperature difference increases with $\\phi$ and depends on $e$."

  - id: equipartition_restored
    kind: paper_claim
    statement: "In the elastic limit e -> 1, tau -> 1."
    section: "Sec. III.C (Energy equipartition breakdown)"
    quote: >-
      In the elastic limit $e\rightarrow 1$ the energy equipartition is restored
      $\tau \rightarrow 1$.

  - id: dilute_limit_of_c
    kind: paper_claim
    statement: "C(nu) -> 1 as nu -> 0, so that alpha -> 1/T0 (classical gas)."
    section: "Sec. IV (Thermal expansion)"
    quote: >-
      In the dilute limit $\nu \rightarrow 0$ and $C(\nu)\rightarrow 1$, and the above
      expression tends to the expected value for a classical gas $\alpha = 1/T_0$.

  - id: linearisation
    kind: paper_argument
    statement: >-
      Eq. (ec1) is linearised to Eq. (eqw); the paper uses the linearised field throughout
      without estimating the error.
    section: "Sec. III (Local temperature difference)"
    quote: >-
      So, linearizing Eq.(\ref{ec1}) the resulting equation may be written in terms of
      $w\equiv T_g^{1/2}$,

  - id: shell_is_hotter
    kind: paper_claim
    statement: "The fluid around the intruder is hotter than the fluid without it (the mechanism's first step)."
    section: "Sec. VI (Conclusions)"
    quote: >-
      So, the region around the intruder its {\it hotter} than the region without intruder.

  - id: lambda_f_definition
    kind: paper_claim
    statement: >-
      The temperature without the intruder decays inward on the scale 1/lambda_F, with
      lambda_F^2 = xi_F / (2 kappa0) from the Enskog dissipation (gammaF) and conductivity (App. A).
    section: "Sec. III (Local temperature difference)"
    quote: >-
      where, $\lambda_{I}^{2}\equiv\xi_I/2\kappa_0$ and $\lambda_{F}^{2}\equiv\xi_F/2\kappa_0$.

  - id: shell_is_less_dense
    kind: paper_claim
    statement: >-
      The hotter fluid is less dense, rho (1 - alpha Delta T_g) (the mechanism's second step: the
      origin of the buoyancy).
    section: "Sec. IV (Thermal expansion)"
    quote: >-
      we can conclude that we also have a change in the {\it effective density}
      ($\rho = nm_I$) of the granular fluid between case 1 and 2, through the thermal expansion
      of volume produced by the difference of temperatures

  - id: large_intruder_rises
    kind: paper_claim
    statement: "A large intruder rises to the top of a vibrated bed (the Brazil-nut effect the model explains)."
    section: "Sec. V (Segregation forces)"
    quote: "a large intruder migrates to the top of a vibrated bed"

  - id: rise_velocity_grows_with_phi
    kind: paper_claim
    statement: "The rise velocity grows with the intruder size."
    section: "Sec. V (Segregation forces)"
    quote: >-
      a large intruder migrates to the top of a vibrated bed, and the rise velocity
      increases with the intruder size.

  - id: cooke_order_of_magnitude
    kind: paper_claim
    statement: "At the Fig. 3/4 parameters z(t) has the order of magnitude of Cooke et al.'s heights."
    section: "Sec. V (Segregation forces)"
    quote: >-
      we obtain that the order of magnitude of $z(t)$ (Fig. 4) coincides with the values
      reported by Cooke {\it et al.} (See Fig. 3 Ref.\cite{Cooke96}).

  - id: duran_fit
    kind: paper_claim
    statement: "u_s (Fig. 5) fits Duran et al.'s measured values for phi > 4."
    value: 4
    unit: "1 (size ratio)"
    section: "Sec. V (Segregation forces), Fig. 5"
    quote: >-
      The plotted solution (\ref{us}), Fig. 5, fits well with the experimental values from
      Ref.\cite{Duran94} for $\phi>4$, shown in Fig. 5.

  - id: phi_2_after_one_minute
    kind: paper_argument
    statement: "z(t) for phi = 2 (Fig. 4) is very close to zero after one minute, the slope very low; so no threshold."
    value: 2
    unit: "1 (size ratio)"
    section: "Sec. V (Segregation forces), Fig. 4"
    quote: >-
      If we see the height profile shown in Fig. 4 for $\phi=2$, we note that it is very
      close to zero after one minute and the slope is very low. Therefore this threshold
      should not exist.

  - id: model_has_no_threshold
    kind: paper_claim
    statement: "The model is continuous in phi: it has no size threshold."
    section: "Sec. V (Segregation forces)"
    quote: "Our model's continuous aspect doesn't allow for the existence of this threshold."

  - id: threshold_is_observational
    kind: paper_argument
    statement: >-
      Duran et al.'s phi_c = 3.3 (no upward motion seen within one hour) reflects how hard
      measurement is in this regime, not a true threshold.
    section: "Sec. V (Segregation forces)"
    quote: >-
      We argue that this discrepancy comes from the fact that experimental measures in
      this regime should be very difficult to carring out. They reported to not have
      observed any upward motion after one hour.

  - id: drag_is_linear
    kind: paper_claim
    statement: "The granular fluid's drag on the intruder is linear in its velocity (Eq. (drag))."
    section: "Sec. V (Segregation forces), Eq. (drag)"
    quote: >-
      The drag force ${\bf f}_d$ is considered to be linear in the velocity of segregation
      ${\bf u}(t)$

  - id: drag_is_stokes
    kind: paper_claim
    statement: "The drag is Stokes's, 6 pi mu r_I u, with the Enskog viscosity mu = mu0 T^{1/2} of Appendix A."
    section: "Sec. V (Segregation forces), Eqs. (drag) and (viscosity)"
    quote: >-
      and is like the Stokes' drag force \begin{equation} {\bf f}_d = -6\pi\mu r_I {\bf u}(t),

  - id: drag_grows_as_r_i
    kind: paper_claim
    statement: "The drag grows in proportion to the intruder's radius, 6 pi mu r_I (Eq. (drag))."
    section: "Sec. V (Segregation forces), Eq. (drag)"
    quote: '{\bf f}_d = -6\pi\mu r_I {\bf u}(t),'

  - id: t0_time_scale
    kind: paper_claim
    statement: "The rise approaches u_s on the time scale t0 phi^{D-1} that the Stokes drag sets (Eq. (u))."
    section: "Sec. V (Segregation forces), Eq. (u)"
    quote: >-
      where the time--scale $t_0$ is given by \begin{equation} t_0 \equiv \frac{\Omega_D \rho }{6\pi D \mu
      r_F^{1-D}}.

not_available: []
