hop.plot{trace = hop.trace{columns = {'t', 'y'}}, y = 'y', kind = 'pie', out = 'a.png'}
