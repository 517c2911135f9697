return select(2, hop.slip{}:apex_map(0.5, {alpha = 0.05, E = 60}))
