return hop.version
