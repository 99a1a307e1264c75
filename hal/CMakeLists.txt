# Backends land with issue 3.
