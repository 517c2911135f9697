hop.trace{columns = 5}
