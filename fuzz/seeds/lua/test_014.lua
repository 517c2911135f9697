hop.trace{columns = {'a', 'b'}, data = {a = {1, 2}, b = {1}}}
