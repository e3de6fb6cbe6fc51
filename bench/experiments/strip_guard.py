# Copies a variants directory with the NaN guard taken out of every fragment shader, the
# manifest's sha256 and byte counts updated: the "without" side of the guard's A/B.
import hashlib, json, re, shutil, sys
from pathlib import Path
src, dst = Path(sys.argv[1]), Path(sys.argv[2])
shutil.copytree(src, dst)
m = json.loads((dst / 'manifest.json').read_text())
guard = re.compile(r'\n[ \t]*if \(any\(notEqual\((\w+), \1\)\)\)\n[ \t]*\{\n[ \t]*discard;\n[ \t]*\}')
n = 0
for f in dst.glob('*.frag'):
    t = f.read_text()
    t2, k = guard.subn('', t)
    n += k
    f.write_text(t2)
def fix(o):
    if isinstance(o, dict):
        if 'path' in o and 'sha256' in o:
            b = (dst / o['path']).read_bytes()
            o['sha256'] = hashlib.sha256(b).hexdigest()
            if 'bytes' in o: o['bytes'] = len(b)
        for v in o.values(): fix(v)
    elif isinstance(o, list):
        for v in o: fix(v)
fix(m)
(dst / 'manifest.json').write_text(json.dumps(m, indent=2))
print(f'removed {n} guards')
