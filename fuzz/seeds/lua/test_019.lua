local t = hop.trace{columns = {'a'}} t:column('b')
