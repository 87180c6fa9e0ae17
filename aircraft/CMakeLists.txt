# Populated by the issues that build this part (see docs/architecture.md).
