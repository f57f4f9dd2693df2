import osmium, sys
DRIVABLE = {"motorway","motorway_link","trunk","trunk_link","primary","primary_link","secondary","secondary_link",
            "tertiary","tertiary_link","unclassified","residential","living_street","service"}
src, dst = sys.argv[1], sys.argv[2]
keep_nodes = set(); 
for w in osmium.FileProcessor(src, osmium.osm.WAY):
    if w.tags.get("highway") in DRIVABLE:
        keep_nodes.update(n.ref for n in w.nodes)
writer = osmium.SimpleWriter(dst, overwrite=True)
n_n = n_w = 0
for obj in osmium.FileProcessor(src, osmium.osm.NODE | osmium.osm.WAY):
    if obj.is_node() and obj.id in keep_nodes:
        writer.add_node(obj); n_n += 1
    elif obj.is_way() and obj.tags.get("highway") in DRIVABLE:
        writer.add_way(obj); n_w += 1
writer.close()
print(dst, n_n, "nodes", n_w, "ways")
