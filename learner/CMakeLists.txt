# learner: see DESIGN.md
