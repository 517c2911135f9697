return tostring(hop.trace{columns = {'t', 'y'}})
