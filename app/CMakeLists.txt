# Filled by its issue; see docs/architecture.md.
