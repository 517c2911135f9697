hop.plot{trace = hop.trace{columns = {'t', 'y'}}, y = 'vz', out = 'a.png'}
