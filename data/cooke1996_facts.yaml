# What the paper's text states about the experiment of Cooke et al. (its Ref. [6],
# LaTeX key Cooke96), with the sentence each fact comes from. Same rules and schema as
# data/duran1994_facts.yaml (data/README.md, data/schemas/facts.schema.json).

paper:
  citation: "L. Trujillo and H. J. Herrmann, Physica A 330 (2003) 519"
  source: "shared/paper/trujillo-herrmann-2003.tex"

reference:
  key: Cooke96
  number_in_paper: 6
  authors: "Cooke et al."
  citation: "W. Cooke et al., Phys. Rev. E 53, 2812 (1996)"
  citation_provenance: >-
    The LaTeX source has no bibliography; the journal reference was added by hand
    from the citation. The number [6] follows from the order of first citation
    (Duran94 is [5]) and matches the Fig. 4 caption's "Ref.[6]".

facts:
  - id: order_of_magnitude_z
    kind: paper_claim
    statement: >-
      At the Fig. 3/4 parameters the order of magnitude of the model's z(t) coincides with
      the heights reported in Cooke et al.'s Fig. 3.
    section: "Sec. V (Segregation forces), paragraph before Fig. 3"
    quote: >-
      we obtain that the order of magnitude of $z(t)$ (Fig. 4) coincides with the values
      reported by Cooke {\it et al.} (See Fig. 3 Ref.\cite{Cooke96}).

  - id: fig4_inset
    kind: paper_claim
    statement: "The inset of the paper's Fig. 4 shows Cooke et al.'s measured heights (their Fig. 3)."
    section: "Fig. 4 caption"
    quote: "Inset: Measured intruder height (Fig. 3, Ref.[6])."

  - id: resembles_height_evolution
    kind: paper_claim
    statement: >-
      The model's z(t) resembles the measured height evolution; the intermittent ascent is
      not described since the model gives mean velocities.
    section: "Sec. V (Segregation forces), paragraph before Fig. 3"
    quote: >-
      Our results resembles the experimental intruder height time evolution described in
      Refs.\cite{Duran94} and \cite{Cooke96}. However the model can not describe the
      intermittent ascent of the intruder since we calculate the mean velocities.

  - id: hele_shaw_size_dependence
    kind: experiment_as_reported_by_paper
    statement: "A Hele-Shaw cell experiment in which the segregation rate increases with the size ratio."
    section: "Sec. I (Introduction)"
    quote: >-
      Experiments in Helle Shaw cells\cite{Duran93,Duran94,Cooke96} observed an intruder
      size dependent behavior, where the segregation rate increases with the size ratio
      between the intruder and the surrounding particles.

not_available:
  - what: "Cooke et al.'s measured heights z(t), their times, error bars and intruder size"
    why: >-
      Shown only in the inset of the paper's Fig. 4, whose image is not in the LaTeX source;
      the original article is not available here. data/cooke1996_points.csv therefore ships
      with its header and no rows.
  - what: "the experiment's parameters (grains, cell, vibration)"
    why: "Not stated in the paper's text."
