# Tests of limbic::geometry; one file per concept.
