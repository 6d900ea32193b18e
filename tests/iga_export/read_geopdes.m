function nurbs = read_geopdes (filename)
% READ_GEOPDES: load the patches of a GeoPDEs multipatch file (# nurbs mesh
% v.2.1, volumes) as Octave NURBS toolbox structures (nrbmak). A short test
% reader: the toolbox writes these files (nrbexport) but cannot read them.
  fid = fopen (filename, 'r');
  if (fid < 0)
    error ('read_geopdes: cannot open %s', filename);
  end
  lines = {};
  while true
    l = fgetl (fid);
    if (~ischar (l)); break; end
    if (isempty (strtrim (l)) || l(1) == '#'); continue; end
    lines{end+1} = l;
  end
  fclose (fid);
  head = str2num (lines{1});
  ndim = head(1); rdim = head(2); np = head(3);
  k = 2;
  for p = 1:np
    if (isempty (str2num (lines{k}))); k = k + 1; end  % patch name
    deg = str2num (lines{k}); k = k + 1;
    ncp = str2num (lines{k}); k = k + 1;
    knots = cell (1, ndim);
    for d = 1:ndim
      knots{d} = str2num (lines{k}); k = k + 1;
    end
    coefs = zeros ([4, ncp]);
    for c = 1:rdim
      coefs(c,:) = str2num (lines{k}); k = k + 1;
    end
    coefs(4,:) = str2num (lines{k}); k = k + 1;
    % the file holds homogeneous coordinates, as the toolbox's coefs do
    nurbs(p) = nrbmak (coefs, knots);
    if (any (nurbs(p).order ~= deg + 1))
      error ('read_geopdes: degree mismatch in patch %d', p);
    end
  end
end
