local ok, e = pcall(hop.trace, {columns = {}}) return e
