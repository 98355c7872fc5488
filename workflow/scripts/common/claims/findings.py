"""The README's "What this replication finds": a few sentences, each built by a function of its
own from rows of the claims table's glance (figures/claims/glance.csv), so that every number in
them is the run's, copied from the row that decides it, and each links to that row.

A sentence function takes the glance rows by anchor ({"the-papers-scene-in-the-dem-1": row, ...})
and returns one Markdown line. A DEM stage that measures one of the forces of (Eqmov) adds, once
its claims section is in the table, a function reading its rows and puts it in FORCE_STAGES in
place of None; until then the findings say that force is not yet measured.
"""

CLAIMS = "figures/claims.md"
ERRATA = "docs/errata.md"
GLOSSARY = "docs/glossary.md"
BEGIN = "<!-- findings: written by the rule tabulate_findings from figures/claims/glance.csv; do not edit -->"
END = "<!-- end of findings -->"


def row(rows, anchor):
    """The glance row `anchor`, or an error naming it (a renumbered claims row needs its sentence
    updated, not a silent gap)."""
    if anchor not in rows:
        raise KeyError(f"findings: the claims table has no row {anchor!r} (figures/claims/glance.csv); "
                       "update the sentence that reads it (common/claims/findings.py)")
    return rows[anchor]


def said(r):
    """A row's verdict, linked to the row, and its deciding numbers: '**verdict** (numbers)'. A
    sentence states the claim and lets the row's verdict answer it, so no wording of its own can
    disagree with the run."""
    return f"[**{r['verdict']}**]({CLAIMS}#{r['anchor']}) ({r['numbers']})"


def mechanism(rows):
    """Does the paper's mechanism exist: a hotter, hence less dense, shell around the intruder?"""
    hot, amount = row(rows, "the-papers-scene-in-the-dem-1"), row(rows, "the-papers-scene-in-the-dem-2")
    light = row(rows, "the-papers-scene-in-the-dem-6")
    beds_hot, beds_light = row(rows, "against-the-dem-1"), row(rows, "against-the-dem-2")
    return ("- **The mechanism**, in the paper's own scene simulated grain by grain (DEM): the shell around the "
            f"intruder is hotter: {said(hot)}; less dense: {said(light)}; hotter by the model's amount: "
            f"{said(amount)}. In vibrated beds, hotter: {said(beds_hot)}; less dense because of the intruder: "
            f"{said(beds_light)}.")


def model(rows):
    """How much of the mechanism the model gets, and which of its simplifications matter."""
    every, step = row(rows, "which-model-the-scene-needs-1"), row(rows, "which-model-the-scene-needs-2")
    return ("- **The model against it**: some level, from the paper's closed form to the inelastic kinetic "
            f"theory, describes every point of the scene: {said(every)}; one step of that ladder moves the model "
            f"furthest: {said(step)}.")


def rise(rows):
    """Does the rise follow from the mechanism: as printed, and with the intruder's weight?"""
    printed, weight = row(rows, "the-papers-claims-7"), row(rows, "with-the-intruders-weight-1")
    measured, beds = row(rows, "with-the-intruders-weight-5"), row(rows, "against-the-dem-3")
    return (f"- **The rise**: a large intruder rises, faster the larger it is, as printed: {said(printed)}; with the "
            f"intruder's weight, which (Eqmov) leaves out: {said(weight)}; with the weight and the density deficit "
            f"the DEM measures: {said(measured)}. The rise velocity grows with φ in the vibrated beds: {said(beds)}.")


def gravity(rows):
    """The intruder under gravity in a fluidised DEM bed: where a same-material intruder goes, whether
    the measured force is the paper's buoyancy, whether the intruder is at the gas's temperature,
    and which model each drive needs."""
    heading = "the-intruder-under-gravity-in-the-dem"
    bath, vibrated = row(rows, f"{heading}-1"), row(rows, f"{heading}-2")
    f_b, temperature = row(rows, f"{heading}-6"), row(rows, f"{heading}-7")
    needs_bath, needs_vibrated = row(rows, f"{heading}-8"), row(rows, f"{heading}-9")
    grows = row(rows, f"{heading}-3")
    return ("under gravity, in a fluidised bed simulated grain by grain: a large same-material intruder rises, with a bath "
            f"driving the grains: {said(bath)}; over a vibrated floor: {said(vibrated)}; released, it rises faster the "
            f"larger it is: {said(grows)}; the measured force on it, less "
            f"Archimedes', is the paper's buoyancy f_b: {said(f_b)}; it is at the gas's temperature: {said(temperature)}; "
            f"a model of the ladder describes the bath drive: {said(needs_bath)}; the vibrated drive: "
            f"{said(needs_vibrated)}.")


def drag(rows):
    """The drag on the intruder in the paper's own scene: whether it is linear, whether it is Eq. (drag)'s
    6πμr_I, whether it grows as r_I, and whether t0 φ^(D−1) is the rise's time scale."""
    heading = "the-drag-in-the-dem"
    linear, stokes = row(rows, f"{heading}-1"), row(rows, f"{heading}-2")
    exponent, time = row(rows, f"{heading}-4"), row(rows, f"{heading}-5")
    return ("in the paper's own scene with a constant force on the intruder, the drag is linear in its velocity: "
            f"{said(linear)}; it is Eq. (drag)'s 6πμr_I with Appendix A's μ: {said(stokes)}; it grows as r_I: "
            f"{said(exponent)}; t0 φ^(D−1) is the time scale of the rise: {said(time)}.")


# The DEM stages that measure the forces of (Eqmov) themselves: (the force, the function that says
# what its claims rows find; None while the stage is being built).
FORCE_STAGES = [
    ("the buoyancy on an intruder under gravity in a fluidised bed", gravity),
    ("the drag on the intruder in the paper's scene", drag),
]


def forces(rows):
    """What the DEM measured of the forces themselves, and which are not yet measured."""
    done = [function(rows) for _, function in FORCE_STAGES if function is not None]
    done = done[:1] + [sentence[0].upper() + sentence[1:] for sentence in done[1:]]  # each after a full stop
    missing = [force for force, function in FORCE_STAGES if function is None]
    line = "- **The forces themselves**: " + " ".join(done)
    if missing:
        line += (" Not yet" if done else "not yet") + " measured in the DEM: " + " and ".join(missing) + "."
    return line


def errata(rows):
    """Which of the paper's results are wrong or impossible, in one line."""
    density = row(rows, "physically-impossible-or-questionable-results-1")
    identical = row(rows, "physically-impossible-or-questionable-results-5")
    dilute = row(rows, "the-papers-claims-5")
    return ("- **Wrong or impossible**: a positive effective density, αΔT below 1, with the printed C(ν): "
            f"{said(density)}; C(ν) → 1 as ν → 0: {said(dilute)}; an intruder identical to the grains does not "
            f"rise: {said(identical)}. Every departure from the printed formulas, with its test: "
            f"[the errata]({ERRATA}).")


def still_open(rows):
    """What remains open."""
    cooke, duran = row(rows, "the-papers-claims-8"), row(rows, "the-papers-claims-9")
    threshold = row(rows, "against-the-dem-5")
    return (f"- **Open**: the experiments, z(t) as Cooke et al.'s: {said(cooke)}; u_s as Duran et al.'s: "
            f"{said(duran)}; φ_c an artefact of the observation time, in the DEM: {said(threshold)}.")


SENTENCES = [mechanism, model, rise, forces, errata, still_open]


def findings(glance_rows):
    """The README's block: BEGIN, an introduction with the symbols' glossary, one line per
    sentence, END."""
    rows = {r["anchor"]: r for r in glance_rows}
    intro = ("Every number below is this run's, from the claims table's rows it links "
             f"([{CLAIMS}]({CLAIMS}); symbols: [the glossary]({GLOSSARY})).")
    return [BEGIN, intro, ""] + [sentence(rows) for sentence in SENTENCES] + [END]
