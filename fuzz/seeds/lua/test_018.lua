local t = hop.trace{columns = {'a'}} t.push(5, {})
