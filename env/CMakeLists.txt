# env: see DESIGN.md
