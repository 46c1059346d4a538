"""The local web UI (``masc ui``): a page per toolbox on NiceGUI. Faces only: it computes nothing itself."""
