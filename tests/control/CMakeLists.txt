# Tests of limbic::control; one file per concept.
