local t = hop.trace{columns = {'a', 'b'}} t:push{a = 1}
