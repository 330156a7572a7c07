# tests/gui: owned by the gui work
