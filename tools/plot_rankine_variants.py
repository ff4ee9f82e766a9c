#!/usr/bin/env python3
"""Figure of docs/validation.md section 4: the KCS's heave and pitch by the forward-speed Rankine
panel method with the hull's conditions about the uniform stream (Neumann-Kelvin) and about the
double-body flow (its m-terms, with its pressure's restoring, and with its free-surface
condition too), with strip theory, against the source's 3-D table.

    python3 tools/plot_rankine_variants.py STRIP.csv UNIFORM.csv DOUBLE_BODY.csv \\
        DOUBLE_BODY_RESTORING.csv DOUBLE_BODY_FREE_SURFACE.csv REFERENCE.csv OUT.png

The CSVs are `propwave rao --format csv` outputs; REFERENCE.csv has the columns lambda_L,
heave_amp, heave_phase, pitch_amp, pitch_phase (method.md's convention).
"""
from plot_common import run  # noqa: E402
from plot_strip_variants import draw  # noqa: E402


def main(strip, uniform, double_body, restoring, free_surface, reference, out):
    draw([(strip, "b-", "strip theory (default)"),
          (uniform, "k-", "Rankine, uniform stream (Neumann-Kelvin)"),
          (double_body, "g--", "Rankine, double-body m-terms"),
          (restoring, "m:", "Rankine, double-body m-terms and restoring"),
          (free_surface, "c-.", "Rankine, double body on the hull and the free surface")],
         reference, out, "KCS, Fr 0.26, head waves: the Rankine method's steady flow")


if __name__ == "__main__":
    run(main, 7, __doc__)
