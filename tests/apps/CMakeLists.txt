# Tests of limbic::apps; one file per concept.
