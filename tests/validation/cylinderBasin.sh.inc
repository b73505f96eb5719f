# Edits of the cylinder basin's dictionaries (tutorials/verticalCylinder3D), in the case folder,
# shared by suite.sh and cylinderChannel.sh. They match the entries by their place, not by the
# tutorial's numbers, and check that each took.

# setCylinderLayers N [WIDTH]: N boundary layers on the walls, plates and cylinder (setupDict's
# wallLayout), the plates max(N, 3) dx thick with their front kept at x = 0.2 m and the back
# wall 0.05 m behind them, the cylinder's foot and the domain box (basin WIDTH m wide, default
# 5) beyond the layers. A cylinder standing on the bed (point1 z = 0) stays there.
setCylinderLayers() {
  local f=system/setupDict n=$1 w=${2:-5} dx pmin bmin dmin g ymax
  [[ "$n" =~ ^[1-9]$ ]] || { echo "setCylinderLayers: layers 1 to 9, not '$n'" >&2; return 1; }
  dx=$(sed -n 's/^dx  *\([0-9.]*\);.*/\1/p' $f)
  read -r pmin bmin dmin g ymax < <(awk -v n="$n" -v dx="$dx" -v w="$w" 'BEGIN { p = 0.2 - (n > 3 ? n : 3) * dx
    b = p - 0.05; g = (n + 1) * dx; p = sprintf("%.9f", p) + 0; b = sprintf("%.9f", b) + 0; printf "%.6g %.6g %.6g %.6g %.6g\n", p, b, b - g, g, w + g }')
  sed -i "s/^wallLayout { layers [0-9]*; }/wallLayout { layers $n; }/" $f
  sed -i "/^domain/,/^}/{s/^    min ([^)]*);/    min ($dmin -$g -$g);/; s/^    max (\([0-9.]*\)  *[0-9.]*  *\([0-9.]*\));/    max (\1 $ymax \2);/}" $f
  sed -i "/^    basin/,/^    }/s/^        min     ([^)]*);/        min     ($bmin 0 0);/" $f
  sed -i "/^    paddle/,/^    }/s/^        min     ([^)]*);/        min     ($pmin 0 0);/" $f
  sed -i "/^    cylinder/,/^    }/s/^\(        point1  *([0-9.]* [0-9.]*\) -[0-9.]*);/\1 -$g);/" $f
  grep -q "^wallLayout { layers $n; }" $f && grep -q "^    min ($dmin -$g -$g);" $f && grep -q "^    max ([0-9.]* $ymax [0-9.]*);" $f &&
    grep -q "^        min     ($bmin 0 0);" $f && grep -q "^        min     ($pmin 0 0);" $f &&
    grep -Eq "^        point1  +\([0-9.]+ [0-9.]+ (-$g|0)\);" $f ||
    { echo "setCylinderLayers: the basin's wallLayout, domain, walls, paddle or cylinder were not found in $f" >&2; return 1; }
}

# setCylinderHCoef C [LAYERS]: h = C dx (constant/sphProperties), with LAYERS boundary layers
# (default ceil(2C): walls as thick as the kernel's support 2h; setCylinderLayers).
setCylinderHCoef() {
  local n=${2:-$(awk -v c="$1" 'BEGIN { n = int(2 * c); if (n < 2 * c) n++; print n }')}
  sed -i "s/^hCoef  *[0-9.]*;/hCoef           $1;/" constant/sphProperties
  grep -q "^hCoef  *$1;" constant/sphProperties || { echo "setCylinderHCoef: no hCoef in constant/sphProperties" >&2; return 1; }
  setCylinderLayers "$n" "${3:-5}"
}
