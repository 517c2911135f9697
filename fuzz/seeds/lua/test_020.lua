t = hop.trace{columns = {'a'}} return 1
