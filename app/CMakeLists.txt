# Entry points land here (cranelab).
