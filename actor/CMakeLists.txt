# actor: see DESIGN.md
