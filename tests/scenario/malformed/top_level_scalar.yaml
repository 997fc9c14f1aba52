This is a note, not a scenario.
