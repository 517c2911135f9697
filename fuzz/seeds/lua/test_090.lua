hop.slip{}:apex_map(0.1, {alpha = 0.3, E = 50})
