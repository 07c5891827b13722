# filled in by the part's own build
