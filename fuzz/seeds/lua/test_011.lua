return getmetatable(hop.trace{columns = {'a'}}).__name
