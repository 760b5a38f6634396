#!/usr/bin/env python3
"""Design tool for transition templates (spec/transitions.md, "Face patterns and parity"): every conforming,
strictly convex quad mesh of a lattice polygon whose boundary vertices are given, with optional interior lattice
points. Exact (fractions); coverage by a 1/16 sample raster plus open-edge bookkeeping; quads below a 2D scaled
Jacobian are skipped. Run as a script for the P2 search (a face with two adjacent refined edges).
Not part of the build or the tests: it produced the candidates the spec lists."""
import itertools, sys, math
from fractions import Fraction as F

def cross(o,a,b): return (a[0]-o[0])*(b[1]-o[1])-(a[1]-o[1])*(b[0]-o[0])
def convex_ccw(q): return all(cross(q[i],q[(i+1)%4],q[(i+2)%4])>0 for i in range(4))
def area2(poly): return sum(poly[i][0]*poly[(i+1)%len(poly)][1]-poly[(i+1)%len(poly)][0]*poly[i][1] for i in range(len(poly)))
def point_in_poly(p, poly):
    n=len(poly); inside=False
    for i in range(n):
        a,b=poly[i],poly[(i+1)%n]
        if cross(a,b,p)==0 and min(a[0],b[0])<=p[0]<=max(a[0],b[0]) and min(a[1],b[1])<=p[1]<=max(a[1],b[1]): return 0
        if (a[1]>p[1])!=(b[1]>p[1]):
            x=a[0]+F(p[1]-a[1])*(b[0]-a[0])/(b[1]-a[1])
            if p[0]<x: inside=not inside
    return 1 if inside else -1

N=4; R=16  # samples per unit
SAMPLES=[(F(2*i+1,2*R),F(2*j+1,2*R)) for i in range(N*R) for j in range(N*R)]

def mask_of(q):
    m=0
    xs=[p[0] for p in q]; ys=[p[1] for p in q]
    for k,(x,y) in enumerate(SAMPLES):
        if min(xs)<x<max(xs) and min(ys)<y<max(ys) and point_in_poly((x,y),list(q))==1: m|=1<<k
    return m

def sj2(q):
    m=1
    for i in range(4):
        o=q[i];a=q[(i+1)%4];b=q[(i-1)%4]
        v1=(a[0]-o[0],a[1]-o[1]);v2=(b[0]-o[0],b[1]-o[1])
        m=min(m,(v1[0]*v2[1]-v1[1]*v2[0])/math.hypot(*v1)/math.hypot(*v2))
    return m

def search(boundary, interior_pts, max_quads=14, min_sj=0.3, limit=100000):
    pts=list(boundary)+list(interior_pts)
    total=area2(boundary)
    bedges=set(frozenset((boundary[i],boundary[(i+1)%len(boundary)])) for i in range(len(boundary)))
    cands=[]; seen=set()
    for combo in itertools.combinations(pts,4):
        for perm in itertools.permutations(combo[1:]):
            q=(combo[0],)+perm
            if not convex_ccw(q) or frozenset(q) in seen: continue
            if sj2(q)<min_sj: continue
            cen=(F(sum(p[0] for p in q),4),F(sum(p[1] for p in q),4))
            if point_in_poly(cen,boundary)!=1: continue
            if any(p not in q and point_in_poly(p,list(q))>=0 for p in boundary): continue
            ok=True
            for i in range(4):
                a,b=q[i],q[(i+1)%4]
                mid=(F(a[0]+b[0],2),F(a[1]+b[1],2))
                r=point_in_poly(mid,boundary)
                if r<0 or (r==0 and frozenset((a,b)) not in bedges): ok=False;break
            if not ok: continue
            # no lattice point of pts on an edge interior is fine only if unused; checked by conformity later
            seen.add(frozenset(q)); cands.append(q)
    info=[(q,mask_of(q),[frozenset((q[i],q[(i+1)%4])) for i in range(4)],area2(list(q))) for q in cands]
    byedge={}
    for it in info:
        for e in it[2]: byedge.setdefault(e,[]).append(it)
    print(len(cands),"candidate quads",file=sys.stderr)
    results=[]
    used_pts=lambda ch: set(p for it in ch for p in it[0])
    def conforming(ch):
        vs=used_pts(ch)
        for it in ch:
            q=it[0]
            for i in range(4):
                a,b=q[i],q[(i+1)%4]
                for p in vs:
                    if p!=a and p!=b and cross(a,b,p)==0 and min(a[0],b[0])<=p[0]<=max(a[0],b[0]) and min(a[1],b[1])<=p[1]<=max(a[1],b[1]): return False
        return True
    def dfs(ch, open_edges, mask, area):
        if len(results)>=limit: return
        if area==total:
            if not open_edges and conforming(ch): results.append([it[0] for it in ch])
            return
        if len(ch)>=max_quads or not open_edges: return
        best=None
        for e in open_edges:
            opts=[it for it in byedge.get(e,[]) if not (it[1]&mask)]
            if best is None or len(opts)<len(best[1]): best=(e,opts)
            if not opts: return
        for it in best[1]:
            ne=set(open_edges)
            for ed in it[2]:
                if ed in ne: ne.remove(ed)
                else: ne.add(ed)
            ch.append(it); dfs(ch, ne, mask|it[1], area+it[3]); ch.pop()
    dfs([], set(bedges), 0, 0)
    return results


def p2_candidates():
    """Face [0,4]^2 (lattice units of the finer neighbours), edges x = 4 and y = 4 refined (4 segments), x = 0 and
    y = 0 coarse (2 segments): every mesh, with its parity, diagonal symmetry and minimum scaled Jacobian."""
    boundary = [(0, 0), (2, 0), (4, 0), (4, 1), (4, 2), (4, 3), (4, 4), (3, 4), (2, 4), (1, 4), (0, 4), (0, 2)]
    interior = [(x, y) for x in (1, 2, 3) for y in (1, 2, 3)]
    rows = []
    for mesh in search(boundary, interior, max_quads=14, min_sj=0.3):
        cells = frozenset(frozenset(q) for q in mesh)
        mirrored = frozenset(frozenset((p[1], p[0]) for p in q) for q in mesh)
        rows.append((len(mesh) % 2 == 0, mirrored == cells, min(sj2(q) for q in mesh), mesh))
    rows.sort(key=lambda r: (not r[0], not r[1], -r[2], len(r[3])))
    return rows


if __name__ == "__main__":
    rows = p2_candidates()
    print(len(rows), "meshes")
    for even, symmetric, quality, mesh in rows[:10]:
        print("even" if even else "odd", "symmetric" if symmetric else "asymmetric", round(quality, 3), len(mesh),
              sorted(tuple(q) for q in mesh))
