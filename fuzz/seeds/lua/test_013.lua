hop.trace{columns = {'a', 3}}
