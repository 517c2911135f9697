local t = hop.trace{columns = {'a'}} t:push{0/0} return t:column('a')[1] ~= t:column('a')[1]
