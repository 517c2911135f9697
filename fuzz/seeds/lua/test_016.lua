local t = hop.trace{columns = {'a'}} t:push{a = 'x'}
