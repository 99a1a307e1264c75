# The GUI lands with issue 4.
