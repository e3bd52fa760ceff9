# tests: see the folder's sources.
