# What the paper's text states about the experiment of Duran et al. (its Ref. [5],
# LaTeX key Duran94), with the sentence each fact comes from.
#
# Rules (checked by workflow/scripts/evidence_data.py and tests/evidence/):
#  - every `quote` is a verbatim excerpt of shared/paper/trujillo-herrmann-2003.tex
#    (LaTeX markup kept; runs of whitespace, including line breaks, compare as one space);
#  - every number under `value` is written in its `quote`, as printed or in the LaTeX form
#    a\times 10^{b} (no number from memory or estimated); a text value ("one hour") is
#    written in the quote verbatim; a unit conversion goes under `value_si` and says so;
#  - what the text does not state is listed under `not_available`, never filled in.
# Format and schema: data/README.md, data/schemas/facts.schema.json.

paper:
  citation: "L. Trujillo and H. J. Herrmann, Physica A 330 (2003) 519"
  source: "shared/paper/trujillo-herrmann-2003.tex"

reference:
  key: Duran94
  number_in_paper: 5
  authors: "Duran et al."
  citation: "J. Duran et al., Phys. Rev. E 50, 5138 (1994)"
  citation_provenance: >-
    The LaTeX source has no bibliography; the journal reference was added by hand
    from the citation. The number [5] follows from the order of first citation in the
    introduction (Herrmann98, Rosato87, Duran93, Knight93, Duran94) and matches the
    Fig. 5 caption's "Ref.[5]".

facts:
  - id: threshold_phi_c
    kind: experiment_as_reported_by_paper
    statement: >-
      Duran et al. claim a segregation size-ratio threshold phi_c = 3.3, below which the
      intruder shows no upward motion.
    value: 3.3
    unit: "1 (size ratio phi = r_I / r_F)"
    section: "Sec. V (Segregation forces), paragraph after Fig. 4"
    quote: >-
      In this experiment, Duran {\it et al.,} claim the experimental evidence of a
      segregation size threshold at $\phi_c=3.3$, below which the intruder does not
      exhibit any upwards motion.

  - id: observation_time_no_motion
    kind: experiment_as_reported_by_paper
    statement: >-
      Below the threshold no upward motion was observed after one hour.
    value: "one hour"
    unit: "time, as written"
    value_si: 3600
    unit_si: "s"
    value_si_note: "unit conversion of 'one hour', not a number of the paper"
    section: "Sec. V (Segregation forces), paragraph after Fig. 4"
    quote: >-
      They reported to not have observed any upward motion after one hour.

  - id: threshold_claim_intro
    kind: experiment_as_reported_by_paper
    statement: "Duran et al. claim experimental evidence for a segregation size threshold."
    section: "Sec. I (Introduction)"
    quote: >-
      They also claim experimental evidence for a segregation size threshold\cite{Duran94}.

  - id: hele_shaw_size_dependence
    kind: experiment_as_reported_by_paper
    statement: >-
      The experiment is one of those in Hele-Shaw cells (quasi two-dimensional) in which the
      segregation rate increases with the size ratio.
    section: "Sec. I (Introduction)"
    quote: >-
      Experiments in Helle Shaw cells\cite{Duran93,Duran94,Cooke96} observed an intruder
      size dependent behavior, where the segregation rate increases with the size ratio
      between the intruder and the surrounding particles.

  - id: two_dimensional_convection
    kind: experiment_as_reported_by_paper
    statement: >-
      Duran et al. observed convection-driven segregation in two dimensions under
      low-amplitude, high-acceleration vibration.
    section: "Sec. I (Introduction)"
    quote: >-
      One is segregation in presence of {\it convection} observed experimentally in three
      dimensions by Knight {\it et al.,}\cite{Knight93}, and by Duran {\it al.,} in two
      dimensions\cite{Duran94}, under conditions of low amplitude and high acceleration
      vibration.

  - id: faster_ascent_larger_intruder
    kind: experiment_as_reported_by_paper
    statement: "The larger the intruder, the faster its ascent."
    section: "Sec. V (Segregation forces), paragraph after Fig. 4"
    quote: >-
      Its agrees with the experimental fact that the larger the radius of the intruder,
      the faster is the ascent, reported by Duran {\it et al.}\cite{Duran94}.

  - id: fit_above_phi_4
    kind: paper_claim
    statement: >-
      The paper's u_s (Eq. (us), Fig. 5) fits Duran et al.'s measured values for phi > 4.
    value: 4
    unit: "1 (lower bound of the size ratios where the fit is claimed)"
    section: "Sec. V (Segregation forces), paragraph after Fig. 4"
    quote: >-
      The plotted solution (\ref{us}), Fig. 5, fits well with the experimental values from
      Ref.\cite{Duran94} for $\phi>4$, shown in Fig. 5.

  - id: fig5_data_source
    kind: paper_claim
    statement: "The data points of Fig. 5 are Duran et al.'s (Ref. [5])."
    section: "Fig. 5 caption"
    quote: "The data points come from Ref.[5]."

  - id: material_aluminium
    kind: model_parameter
    statement: >-
      The model parameters of Fig. 5 use the material density of aluminium, 2.7 g cm^-3.
      The text does not say that these are the beads of Duran et al.'s experiment.
    value: 2.7
    unit: "g cm^-3"
    section: "Fig. 5 caption"
    quote: >-
      The parameters are: mass particle density of 2.7 gcm$^{-3}$ (Aluminum),
      $r_F=0.75$ cm, $e=0.85$, $\nu=0.25$, $N= 5\times 10^3$, $g=100$ cms$^{-2}$,
      $r_0=2r_I$ and $T_0=126\times 10^{6}$ gcm$^2$s$^{-2}$.

  - id: fig5_model_parameters
    kind: model_parameter
    statement: "The full parameter set of Fig. 5 (the scene the evidence figures use)."
    value:
      rho: 2.7
      r_F: 0.75
      e: 0.85
      nu: 0.25
      N: 5000
      g: 100
      r0_ratio: 2
      T0: 126.0e+6
    unit: "CGS (rho g cm^-3, r_F cm, g cm s^-2, T0 g cm^2 s^-2)"
    section: "Fig. 5 caption"
    quote: >-
      The parameters are: mass particle density of 2.7 gcm$^{-3}$ (Aluminum),
      $r_F=0.75$ cm, $e=0.85$, $\nu=0.25$, $N= 5\times 10^3$, $g=100$ cms$^{-2}$,
      $r_0=2r_I$ and $T_0=126\times 10^{6}$ gcm$^2$s$^{-2}$.

  - id: paper_argument_difficult_regime
    kind: paper_argument
    statement: >-
      The paper attributes the threshold to measurements being very difficult in this
      regime, and argues from its Fig. 4 (phi = 2, Fig. 3/4 parameters) that the
      threshold should not exist.
    section: "Sec. V (Segregation forces), paragraph after Fig. 4"
    quote: >-
      We argue that this discrepancy comes from the fact that experimental measures in
      this regime should be very difficult to carring out.

  - id: paper_argument_phi_2_one_minute
    kind: paper_argument
    statement: >-
      The paper's z(t) for phi = 2 (Fig. 4, parameters of Figs. 3-4, not of Fig. 5) is
      very close to zero after one minute.
    value: 2
    unit: "1 (size ratio)"
    section: "Sec. V (Segregation forces), paragraph after Fig. 4"
    quote: >-
      If we see the height profile shown in Fig. 4 for $\phi=2$, we note that it is very
      close to zero after one minute and the slope is very low. Therefore this threshold
      should not exist.

not_available:
  - what: "Duran et al.'s measured rise velocities, their error bars and the size ratios they were measured at"
    why: >-
      Shown only as points in the paper's Fig. 5, whose image is not in the LaTeX source
      (\psfig{file= ,...} is empty); the original article is not available here.
      data/duran1994_points.csv therefore ships with its header and no rows.
  - what: "the size-ratio range of Fig. 5's points"
    why: "The text says only that the fit is good for phi > 4."
  - what: "the experiment's grain material, grain radius, restitution coefficient, packing fraction, cell size, vibration frequency and amplitude"
    why: >-
      The paper gives model parameters in the Fig. 5 caption (aluminium density, r_F = 0.75 cm,
      ...) but never states that they are the experiment's.
  - what: "the experiment's detection criterion (how large a rise counts as 'upward motion')"
    why: >-
      Not stated. The observation_threshold figure therefore uses stated assumptions
      (config/config.yaml, evidence.observation_threshold.detection): 1 cm and one grain
      diameter 2 r_F.
  - what: "the observation times of the experiment other than 'one hour'"
    why: "Not stated."
