local t = hop.trace{columns = {'a'}} t:push{1, 2}
