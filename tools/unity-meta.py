#!/usr/bin/env python3
"""Create the Unity .meta file for every file and folder in the package that lacks one.

Unity ignores a file in a git package that has no committed .meta, and two assets with one GUID break
each other, so every new file gets a fresh random GUID here, once, and is committed with it.
Folders whose name ends in '~' (Samples~, Documentation~) are hidden from Unity and need none.

usage: tools/unity-meta.py [--check]   (--check: list missing/orphaned metas, or .onnx/.bvh metas that do not
                                       name our importer, and exit 1 if any)
"""
import os
import sys
import uuid

PACKAGE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Packages", "com.temporalik")

FOLDER = "fileFormatVersion: 2\nguid: {guid}\nfolderAsset: yes\nDefaultImporter:\n  externalObjects: {{}}\n  userData: \n  assetBundleName: \n  assetBundleVariant: \n"
SCRIPT = "fileFormatVersion: 2\nguid: {guid}\nMonoImporter:\n  externalObjects: {{}}\n  serializedVersion: 2\n  defaultReferences: []\n  executionOrder: 0\n  icon: {{instanceID: 0}}\n  userData: \n  assetBundleName: \n  assetBundleVariant: \n"
ASMDEF = "fileFormatVersion: 2\nguid: {guid}\nAssemblyDefinitionImporter:\n  externalObjects: {{}}\n  userData: \n  assetBundleName: \n  assetBundleVariant: \n"
TEXT = "fileFormatVersion: 2\nguid: {guid}\nTextScriptImporter:\n  externalObjects: {{}}\n  userData: \n  assetBundleName: \n  assetBundleVariant: \n"
DEFAULT = "fileFormatVersion: 2\nguid: {guid}\nDefaultImporter:\n  externalObjects: {{}}\n  userData: \n  assetBundleName: \n  assetBundleVariant: \n"
PACKAGE_MANIFEST = "fileFormatVersion: 2\nguid: {guid}\nPackageManifestImporter:\n  externalObjects: {{}}\n  userData: \n  assetBundleName: \n  assetBundleVariant: \n"

SCRIPTED = "fileFormatVersion: 2\nguid: {guid}\nScriptedImporter:\n  internalIDToNameTable: []\n  externalObjects: {{}}\n  serializedVersion: 2\n  userData: \n  assetBundleName: \n  assetBundleVariant: \n  script: {{fileID: 11500000, guid: {importer}, type: 3}}\n"

TEXT_EXT = {".md", ".txt", ".json", ".bytes", ".csv", ".xml", ".html", ".yaml"}
# Extensions our own ScriptedImporters claim: their metas name the importer script, because Unity cannot rewrite
# the .meta files of a package installed from git.
IMPORTERS = {".onnx": "Editor/OnnxModelImporter.cs", ".bvh": "Editor/BvhImporter.cs"}


def importer_guid(ext):
    script = os.path.join(PACKAGE, IMPORTERS[ext]) + ".meta"
    with open(script) as f:
        for line in f:
            if line.startswith("guid:"):
                return line.split(":", 1)[1].strip()
    raise SystemExit(f"no guid in {script}")


def template(path):
    if os.path.isdir(path):
        return FOLDER
    name = os.path.basename(path)
    ext = os.path.splitext(name)[1].lower()
    if name == "package.json":
        return PACKAGE_MANIFEST
    if ext == ".cs":
        return SCRIPT
    if ext in (".asmdef", ".asmref"):
        return ASMDEF
    if ext in IMPORTERS:
        return SCRIPTED.replace("{importer}", importer_guid(ext))
    if ext in TEXT_EXT:
        return TEXT
    return DEFAULT


def hidden(rel):
    return any(part.endswith("~") or part.startswith(".") for part in rel.split(os.sep))


def walk():
    for root, dirs, files in os.walk(PACKAGE):
        dirs[:] = [d for d in dirs if not d.endswith("~") and not d.startswith(".") and d not in ("bin", "obj")]
        for name in dirs + files:
            path = os.path.join(root, name)
            if name.endswith(".meta") or hidden(os.path.relpath(path, PACKAGE)):
                continue
            yield path


def orphans():
    for root, dirs, files in os.walk(PACKAGE):
        dirs[:] = [d for d in dirs if not d.endswith("~")]
        for name in files:
            if name.endswith(".meta") and not os.path.exists(os.path.join(root, name[:-5])):
                yield os.path.join(root, name)


def main():
    check = "--check" in sys.argv
    missing = [p for p in walk() if not os.path.exists(p + ".meta")]
    orphaned = list(orphans())
    wrong_importer = []
    for p in walk():
        ext = os.path.splitext(p)[1].lower()
        if ext in IMPORTERS and os.path.exists(p + ".meta"):
            with open(p + ".meta") as f:
                text = f.read()
            if importer_guid(ext) not in text:
                wrong_importer.append(p)
    if check:
        for p in wrong_importer:
            print("meta does not name the importer:", os.path.relpath(p, PACKAGE))
        for p in missing:
            print("missing .meta:", os.path.relpath(p, PACKAGE))
        for p in orphaned:
            print("orphaned .meta:", os.path.relpath(p, PACKAGE))
        sys.exit(1 if missing or orphaned or wrong_importer else 0)
    for p in missing:
        with open(p + ".meta", "w", newline="\n") as f:
            f.write(template(p).format(guid=uuid.uuid4().hex))
        print("created", os.path.relpath(p + ".meta", PACKAGE))
    for p in wrong_importer:
        # Keep the GUID (references to the asset survive); only the importer section changes.
        with open(p + ".meta") as f:
            guid = next(l.split(":", 1)[1].strip() for l in f if l.startswith("guid:"))
        with open(p + ".meta", "w", newline="\n") as f:
            f.write(template(p).format(guid=guid))
        print("importer set", os.path.relpath(p + ".meta", PACKAGE))
    for p in orphaned:
        print("orphaned (delete it or restore its file):", os.path.relpath(p, PACKAGE))


if __name__ == "__main__":
    main()
