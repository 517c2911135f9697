hop.slip{}:apex_map(0.5, {alpha = 0.3, E = 1})
