# Tests of limbic::planning; one file per concept.
